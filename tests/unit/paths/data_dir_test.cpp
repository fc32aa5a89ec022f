#include "paths/data_dir.hpp"

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

namespace fs = std::filesystem;
using namespace gnc::paths;

namespace {

// The variable is this test's own, so that a developer's GNC_CONFIG cannot change the outcome.
constexpr const char* kVar = "GNC_PATHS_TEST_FILE";

}  // namespace

TEST(DataDir, IsShareBesideTheExecutablesBinDirectory) {
  const fs::path exe_dir = executable_dir();
  EXPECT_TRUE(fs::exists(exe_dir / "paths_tests")) << exe_dir;
  EXPECT_EQ(data_dir(), (exe_dir.parent_path() / "share" / "iss-gnc").lexically_normal());
}

TEST(DataDir, TheBuildTreeMirrorsTheInstalledLayout) {
  // build/share/iss-gnc links to deploy/ and the console's page: the files a program finds built are the ones it
  // finds installed.
  for (const char* file : {"config/iss.json", "dds/profiles.xml", "graph/topology.json", "console/web/index.html",
                           "launch/placement.py", "security/make-pki.sh"})
    EXPECT_TRUE(fs::is_regular_file(data_dir() / file)) << data_dir() / file;
}

TEST(DataFile, TheEnvironmentComesBeforeTheDataDirectory) {
  ::unsetenv(kVar);
  EXPECT_EQ(data_file(kVar, "config/iss.json"), (data_dir() / "config/iss.json").string());
  ::setenv(kVar, "", 1);  // set but empty: as if unset
  EXPECT_EQ(data_file(kVar, "config/iss.json"), (data_dir() / "config/iss.json").string());
  ::setenv(kVar, "/elsewhere/mission.json", 1);
  EXPECT_EQ(data_file(kVar, "config/iss.json"), "/elsewhere/mission.json");
  ::unsetenv(kVar);
}
