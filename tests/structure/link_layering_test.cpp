// The direction of dependencies at link level (ARCHITECTURE.md): each
// library links, directly or through others, only what is below it. CMake
// writes every library's link closure at configure time
// (lib/CMakeLists.txt, link_closure.txt); a target_link_libraries line that
// reaches across a forbidden edge (the runner linking the engine through
// io, as it once did) fails here, naming both libraries.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

// What each library may link besides itself. io is two libraries:
// triax_io_files (artifacts, config, text: no physics) and triax_io (the
// engine's states in files).
const std::map<std::string, std::set<std::string>> kAllowedLinks = {
    {"triax_core", {}},
    {"triax_dem", {"triax_core"}},
    {"triax_analysis", {"triax_core", "triax_dem"}},
    {"triax_protocols", {"triax_core", "triax_dem", "triax_analysis"}},
    {"triax_io_files", {"triax_core"}},
    {"triax_io", {"triax_core", "triax_io_files", "triax_dem"}},
    {"triax_fit", {"triax_core", "triax_io_files"}},
    {"triax_report", {"triax_core", "triax_io_files", "triax_fit"}},
    {"triax_pipeline", {"triax_core", "triax_io_files"}},
    {"triax_stage",
     {"triax_core", "triax_dem", "triax_analysis", "triax_protocols", "triax_io_files", "triax_io", "triax_fit",
      "triax_report"}},
};

// "lib: a b c" lines into lib -> {a, b, c}.
std::map<std::string, std::set<std::string>> parse_closure(std::istream& in) {
  std::map<std::string, std::set<std::string>> closure;
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::istringstream links(line.substr(colon + 1));
    std::set<std::string>& reached = closure[line.substr(0, colon)];
    for (std::string link; links >> link;) reached.insert(link);
  }
  return closure;
}

// Every forbidden link, as "A links B: A may link only ...".
std::vector<std::string> violations(const std::map<std::string, std::set<std::string>>& closure) {
  std::vector<std::string> found;
  for (const auto& [library, reached] : closure) {
    const auto allowed = kAllowedLinks.find(library);
    if (allowed == kAllowedLinks.end()) {
      found.push_back(library + ": a library the link layering test does not know: add it to kAllowedLinks");
      continue;
    }
    for (const std::string& link : reached)
      if (link != library && allowed->second.count(link) == 0) found.push_back(library + " links " + link);
  }
  return found;
}

TEST(LinkLayering, EveryLibraryLinksOnlyWhatIsBelowIt) {
  std::ifstream in(TRIAX_LINK_CLOSURE);
  ASSERT_TRUE(in) << TRIAX_LINK_CLOSURE << ": not written by the configure step";
  const auto closure = parse_closure(in);
  // Every library of the house plan is in the file: a renamed target cannot
  // silently drop out of the check.
  for (const auto& [library, allowed] : kAllowedLinks) EXPECT_EQ(closure.count(library), 1u) << library;
  for (const std::string& v : violations(closure)) ADD_FAILURE() << v;
}

TEST(LinkLayering, TheCheckFindsAForbiddenLinkAndAnUnknownLibrary) {
  std::istringstream in("triax_pipeline: triax_core triax_dem triax_io_files\ntriax_core:\ntriax_new: triax_core\n");
  const std::vector<std::string> found = violations(parse_closure(in));
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0], "triax_new: a library the link layering test does not know: add it to kAllowedLinks");
  EXPECT_EQ(found[1], "triax_pipeline links triax_dem");
}

}  // namespace
