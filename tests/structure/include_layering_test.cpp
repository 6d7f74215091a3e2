// The direction of dependencies (ARCHITECTURE.md), held by the sources
// themselves: every #include "X/..." in lib/Y must be an edge the house
// plan allows. A new include across a forbidden edge fails here, naming
// the file, the line and the rule, before it becomes a habit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// What each library may include besides itself. core and dem stand on
// nothing of ours (dem: core only); fit knows nothing of the DEM;
// pipeline knows nothing of physics.
const std::map<std::string, std::set<std::string>> kAllowed = {
    {"core", {}},
    {"dem", {"core"}},
    {"analysis", {"core", "dem"}},
    {"protocols", {"core", "dem", "analysis"}},
    // io serialises states (dem) and knows no protocol.
    {"io", {"core", "dem"}},
    {"fit", {"core", "io"}},
    {"report", {"core", "io", "fit"}},
    {"pipeline", {"core", "io"}},
    {"stage", {"core", "dem", "analysis", "protocols", "io", "fit", "report"}},
};

// The top folder of a line's `#include "folder/..."`, or "" when the line
// is not a quoted include of a path with a folder. (Not std::regex: GCC 12
// warns inside it at -O1 with the sanitizers, and CI builds with -Werror.)
std::string included_folder(const std::string& line) {
  std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string::npos || line[i] != '#') return "";
  i = line.find_first_not_of(" \t", i + 1);
  if (i == std::string::npos || line.compare(i, 7, "include") != 0) return "";
  i = line.find_first_not_of(" \t", i + 7);
  if (i == std::string::npos || line[i] != '"') return "";
  const std::size_t slash = line.find('/', i + 1);
  if (slash == std::string::npos) return "";
  const std::string folder = line.substr(i + 1, slash - i - 1);
  for (char c : folder)
    if (!((c >= 'a' && c <= 'z') || c == '_')) return "";
  return folder;
}

// lib/io is two libraries (lib/io/CMakeLists.txt): these headers are
// triax_io's, which links the engine; the rest are triax_io_files'. The
// libraries that link only triax_io_files may not include them.
const std::set<std::string> kIoHeadersWithTheEngine = {"io/content_hash.hpp", "io/engine_config.hpp",
                                                       "io/sphere_csv.hpp", "io/state_file.hpp",
                                                       "io/state_xdmf.hpp"};
const std::set<std::string> kLinksIoFilesOnly = {"fit", "report", "pipeline"};

// The quoted path of an include line whose folder is known ("io/hdf5.hpp").
std::string included_path(const std::string& line) {
  const std::size_t open = line.find('"');
  const std::size_t close = open == std::string::npos ? open : line.find('"', open + 1);
  return close == std::string::npos ? "" : line.substr(open + 1, close - open - 1);
}

struct Violation {
  std::string where, included, rule;
};

// Every forbidden include under root/lib, named relative to root.
std::vector<Violation> violations(const fs::path& root) {
  const fs::path lib = root / "lib";
  std::vector<Violation> found;
  for (const fs::directory_entry& dir : fs::directory_iterator(lib)) {
    if (!dir.is_directory()) continue;
    const std::string library = dir.path().filename().string();
    const auto allowed = kAllowed.find(library);
    if (allowed == kAllowed.end()) {
      found.push_back({dir.path().string(), "", "a library the layering test does not know: add it to kAllowed"});
      continue;
    }
    for (const fs::directory_entry& file : fs::recursive_directory_iterator(dir.path())) {
      const std::string ext = file.path().extension().string();
      if (ext != ".cpp" && ext != ".hpp" && ext != ".in") continue;
      std::ifstream in(file.path());
      std::string line;
      for (int number = 1; std::getline(in, line); ++number) {
        const std::string target = included_folder(line);
        if (target.empty()) continue;
        const std::string where = fs::relative(file.path(), root).string() + ":" + std::to_string(number);
        if (target == "io" && kLinksIoFilesOnly.count(library) != 0 &&
            kIoHeadersWithTheEngine.count(included_path(line)) != 0) {
          found.push_back({where, target,
                           library + " links triax_io_files only; " + included_path(line) + " is triax_io's"});
          continue;
        }
        if (target == library || allowed->second.count(target) != 0) continue;
        if (kAllowed.count(target) == 0) continue;  // not one of ours (e.g. "yaml-cpp/...")
        found.push_back({where, target, library + " may not include " + target});
      }
    }
  }
  return found;
}

TEST(IncludeLayering, EveryIncludeInLibFollowsTheDirectionOfDependencies) {
  for (const Violation& v : violations(TRIAX_SOURCE_DIR)) ADD_FAILURE() << v.where << ": includes " << v.included << "/: " << v.rule;
}

TEST(IncludeLayering, ReadsTheFolderOfAQuotedInclude) {
  EXPECT_EQ(included_folder("#include \"dem/system.hpp\""), "dem");
  EXPECT_EQ(included_folder("  #  include \"io/hdf5.hpp\"  // why"), "io");
  EXPECT_EQ(included_folder("#include <vector>"), "");
  EXPECT_EQ(included_folder("#include \"local.hpp\""), "");
  EXPECT_EQ(included_folder("#include \"yaml-cpp/yaml.h\""), "");
  EXPECT_EQ(included_folder("// #include \"dem/system.hpp\""), "");
}

TEST(IncludeLayering, TheCheckFindsAForbiddenIncludeAndPassesAnAllowedOne) {
  const fs::path root = fs::temp_directory_path() / ("triax-layering-" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "lib" / "dem");
  fs::create_directories(root / "lib" / "pipeline");
  std::ofstream(root / "lib" / "dem" / "step.cpp") << "#include \"core/input_error.hpp\"\n#include <vector>\n"
                                                       "#include \"io/state_file.hpp\"\n";
  std::ofstream(root / "lib" / "pipeline" / "run.cpp") << "#include \"pipeline/store.hpp\"\n#include \"io/text_file.hpp\"\n"
                                                          "  #include \"fit/peaks.hpp\"\n#include \"yaml-cpp/yaml.h\"\n"
                                                          "#include \"io/state_file.hpp\"\n";
  const std::vector<Violation> found = violations(root);
  fs::remove_all(root);
  ASSERT_EQ(found.size(), 3u);
  std::map<std::string, std::string> rule_at;
  for (const Violation& v : found) rule_at[v.where] = v.rule;
  EXPECT_EQ(rule_at["lib/dem/step.cpp:3"], "dem may not include io");
  EXPECT_EQ(rule_at["lib/pipeline/run.cpp:3"], "pipeline may not include fit");
  EXPECT_EQ(rule_at["lib/pipeline/run.cpp:5"], "pipeline links triax_io_files only; io/state_file.hpp is triax_io's");
}

}  // namespace
