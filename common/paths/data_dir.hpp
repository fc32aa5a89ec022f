#pragma once
// The installed layout, found from the running executable: <prefix>/bin/<program> reads <prefix>/share/iss-gnc/.
// The build tree has the same layout (build/bin and build/share/iss-gnc, whose entries link to deploy/ and
// services/console/web), so a program finds the same files built or installed, wherever the prefix is.
#include <filesystem>
#include <string>

namespace gnc::paths {

// The directory of the running executable (/proc/self/exe, symlinks resolved).
std::filesystem::path executable_dir();

// <executable_dir>/../share/iss-gnc, normalised.
std::filesystem::path data_dir();

// The search path of one data file: the value of `env_var` when it is set and not empty, else
// data_dir()/relative. An explicit command-line option (--config ...) is taken before either by its caller.
std::string data_file(const char* env_var, const std::string& relative);

}  // namespace gnc::paths
