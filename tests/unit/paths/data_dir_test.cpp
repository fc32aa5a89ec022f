#include "paths/data_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <utility>

#include <gtest/gtest.h>

namespace fs = std::filesystem;
using namespace gnc::paths;

namespace {

// The variable is this test's own, so that a developer's GNC_CONFIG cannot change the outcome.
constexpr const char* kVar = "GNC_PATHS_TEST_FILE";

}  // namespace

TEST(DataDir, IsShareBesideTheExecutablesBinDirectory) {
  const fs::path exe_dir = executable_dir();
  EXPECT_TRUE(fs::is_regular_file(exe_dir / "paths_tests")) << exe_dir;  // this very test program
  // Written out as a path, not with "..": the build tree's build/bin and build/share/iss-gnc.
  EXPECT_EQ(data_dir(), exe_dir.parent_path() / "share" / "iss-gnc");
  EXPECT_TRUE(fs::equivalent(data_dir(), fs::path(GNC_TEST_BUILD_DIR) / "share" / "iss-gnc"));
}

TEST(DataDir, TheBuildTreeMirrorsTheInstalledLayout) {
  // build/share/iss-gnc links to deploy/ and the console's page: a program in build/bin reads the sources' files.
  const fs::path source(GNC_TEST_SOURCE_DIR);
  const std::pair<const char*, const char*> files[] = {
      {"config/iss.json", "deploy/config/iss.json"},
      {"dds/profiles.xml", "deploy/dds/profiles.xml"},
      {"graph/topology.json", "deploy/graph/topology.json"},
      {"launch/graph_args.py", "deploy/launch/graph_args.py"},
      {"security/make-pki.sh", "deploy/security/make-pki.sh"},
      {"console/web/index.html", "services/console/web/index.html"}};
  for (const auto& [installed, in_tree] : files)
    EXPECT_TRUE(fs::exists(data_dir() / installed) && fs::equivalent(data_dir() / installed, source / in_tree))
        << data_dir() / installed << " is not " << source / in_tree;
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
