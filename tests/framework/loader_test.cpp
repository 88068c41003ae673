// Loading plugins: every way a library can be wrong gives a clear error naming it, and
// a good plugin's stage types become available.

#include <algorithm>
#include <fstream>

#include "pnlidar/registry.h"
#include "pnlidar/shipped_files.h"
#include "test_support.h"

namespace pnlidar::test {
namespace {

std::string errors_of(const StageRegistry& r) { return r.load_errors().str(); }

TEST(PluginLoader, LoadsTheGoodFixtureAndListsItsStageTypes) {
  StageRegistry r;
  r.load_path(fixture("good"));
  EXPECT_TRUE(r.load_errors().empty()) << errors_of(r);
  ASSERT_NE(r.find("fixture.counter"), nullptr);
  EXPECT_EQ(r.find("fixture.counter")->contract.category_value(), Category::Source);
  EXPECT_NE(r.find("fixture.counter")->library.find("pnlidar_fixture_good.so"), std::string::npos);
  ASSERT_EQ(r.plugins().size(), 1u);
  EXPECT_EQ(r.plugins()[0].name, "fixture_good");
  EXPECT_EQ(r.plugins()[0].types.size(), 11u);
}

TEST(PluginLoader, RefusesALibraryWithoutAManifest) {
  StageRegistry r;
  r.load_path(fixture("no_manifest"));
  EXPECT_NE(errors_of(r).find("pnlidar_fixture_no_manifest.so"), std::string::npos) << errors_of(r);
  EXPECT_NE(errors_of(r).find("not a pnlidar plugin"), std::string::npos) << errors_of(r);
  EXPECT_TRUE(r.type_names().empty());
}

TEST(PluginLoader, RefusesAnAbiMismatchNamingBothVersions) {
  StageRegistry r;
  r.load_path(fixture("abi_mismatch"));
  std::string e = errors_of(r);
  EXPECT_NE(e.find("plugin ABI version 999"), std::string::npos) << e;
  EXPECT_NE(e.find("framework's ABI version " + std::to_string(PNLIDAR_PLUGIN_ABI_VERSION)), std::string::npos) << e;
}

TEST(PluginLoader, RefusesAFingerprintMismatchNamingBoth) {
  StageRegistry r;
  r.load_path(fixture("fingerprint_mismatch"));
  std::string e = errors_of(r);
  EXPECT_NE(e.find("eigen_max_align=64"), std::string::npos) << e;
  EXPECT_NE(e.find(framework_build_fingerprint()), std::string::npos) << e;
}

TEST(PluginLoader, TurnsAnExceptionInRegistrationIntoAnError) {
  StageRegistry r;
  r.load_path(fixture("throws_in_register"));
  std::string e = errors_of(r);
  EXPECT_NE(e.find("fixture_throws_in_register"), std::string::npos) << e;
  EXPECT_NE(e.find("deliberate failure while registering"), std::string::npos) << e;
}

TEST(PluginLoader, ReportsADuplicateStageTypeNamingBothLibraries) {
  StageRegistry r;
  r.load_path(fixture("good"));
  r.load_path(fixture("duplicate"));
  std::string e = errors_of(r);
  EXPECT_NE(e.find("stage type 'fixture.counter' is registered twice"), std::string::npos) << e;
  EXPECT_NE(e.find("pnlidar_fixture_good.so"), std::string::npos) << e;
  EXPECT_NE(e.find("pnlidar_fixture_duplicate.so"), std::string::npos) << e;
  // The first registration stays in force.
  EXPECT_NE(r.find("fixture.counter")->library.find("good"), std::string::npos);
}

TEST(PluginLoader, RefusesALibraryWithAnUnresolvedSymbolAtLoadTime) {
  StageRegistry r;
  r.load_path(fixture("unresolved"));
  std::string e = errors_of(r);
  EXPECT_NE(e.find("cannot load plugin"), std::string::npos) << e;
  EXPECT_NE(e.find("pnlidar_fixture_symbol_nobody_defines"), std::string::npos) << e;
  EXPECT_EQ(r.find("fixture.uses_missing"), nullptr);
}

TEST(PluginLoader, RefusesAFileThatIsNotALibraryAtAll) {
  TempDir tmp;
  { std::ofstream(tmp / "pnlidar_garbage.so") << "this is not an ELF file\n"; }
  StageRegistry r;
  r.load_path(tmp.path());
  std::string e = errors_of(r);
  EXPECT_NE(e.find("pnlidar_garbage.so"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot load plugin"), std::string::npos) << e;
  ASSERT_EQ(r.plugins().size(), 1u);
  EXPECT_FALSE(r.plugins()[0].error.empty());
}

TEST(PluginLoader, RejectsMalformedStageTypesButKeepsTheGoodOnes) {
  StageRegistry r;
  r.load_path(fixture("bad_type_name"));
  std::string e = errors_of(r);
  EXPECT_NE(e.find("'NoFamily' is not of the form <family>.<name>"), std::string::npos) << e;
  EXPECT_NE(e.find("parameter 'x' declared twice"), std::string::npos) << e;
  EXPECT_EQ(r.find("fixture.oddly"), nullptr);
  EXPECT_NE(r.find("fixture.fine"), nullptr);
}

TEST(PluginLoader, ReportsAMissingPathAtTheLocationThatNamedIt) {
  StageRegistry r;
  r.load_path("/nonexistent/plugins", SourceLocation{"p.yaml", 3, 5});
  EXPECT_NE(errors_of(r).find("p.yaml:3:5: plugin path '/nonexistent/plugins' does not exist"), std::string::npos)
      << errors_of(r);
}

TEST(PluginLoader, LoadsEachFileOnceEvenWhenNamedTwice) {
  StageRegistry r;
  r.load_path(fixture("good"));
  r.load_path(fixture("good") / "pnlidar_fixture_good.so");
  EXPECT_TRUE(r.load_errors().empty()) << errors_of(r);
  EXPECT_EQ(r.plugins().size(), 1u);
}

TEST(PluginLoader, SearchesPnlidarPluginPathInOrder) {
  std::string value = fixture("good").string() + ":" + fixture("duplicate").string();
  ::setenv("PNLIDAR_PLUGIN_PATH", value.c_str(), 1);
  auto dirs = StageRegistry::env_plugin_dirs();
  ::unsetenv("PNLIDAR_PLUGIN_PATH");
  ASSERT_EQ(dirs.size(), 2u);
  EXPECT_EQ(dirs[0], fixture("good"));
  EXPECT_EQ(dirs[1], fixture("duplicate"));
}

TEST(PluginLoader, BuiltinFolderSitsNextToTheFrameworkLibrary) {
  auto dir = StageRegistry::builtin_plugin_dir();
  EXPECT_EQ(dir.filename(), "plugins");
  EXPECT_EQ(dir.parent_path().filename(), "pnlidar");
  EXPECT_TRUE(std::filesystem::exists(dir.parent_path().parent_path() / "libpnlidar.so"));
}

// In the build tree the shipped files are the source tree's pipelines/ (the installed copy
// is checked by the sdk test, against an installed tree).
TEST(ShippedFiles, FindsAShippedScenarioByNameWithOrWithoutItsExtension) {
  const auto dirs = shipped_pipeline_dirs();
  ASSERT_FALSE(dirs.empty());
  const auto tiny = find_shipped_file("scenarios", "tiny", ".yaml");
  ASSERT_TRUE(tiny.has_value());
  EXPECT_EQ(tiny->filename(), "tiny.yaml");
  EXPECT_TRUE(std::filesystem::is_regular_file(*tiny));
  EXPECT_EQ(find_shipped_file("scenarios", "tiny.yaml", ".yaml"), tiny);
  EXPECT_FALSE(find_shipped_file("scenarios", "no_such_scenario", ".yaml").has_value());
  EXPECT_FALSE(find_shipped_file("scenarios", "../scenarios/tiny", ".yaml").has_value());  // names only
  EXPECT_FALSE(find_shipped_file("scenarios", "", ".yaml").has_value());
  const auto names = shipped_file_names("scenarios", ".yaml");
  EXPECT_NE(std::find(names.begin(), names.end(), "tiny"), names.end());
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
}

}  // namespace
}  // namespace pnlidar::test
