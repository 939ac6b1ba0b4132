// The layer rule, checked by the project itself from the #include lines of its sources:
//   engine <- analysis <- viz <- {qt_ui, cli}
// engine and analysis include no VTK, Qt or OpenCV; viz includes no Qt; no layer includes one above it; in
// qt_ui only the bridge (vtk_panel.cpp) includes VTK.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Include {
  std::string file, header;
  int line;
};

std::vector<Include> includes_of(const std::string& layer) {
  std::vector<Include> out;
  const fs::path dir = fs::path(AGEWALK_SOURCE_DIR) / layer;
  const std::regex include(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".h" && ext != ".cpp" && ext != ".hpp") continue;
    std::ifstream in(e.path());
    std::string text;
    for (int n = 1; std::getline(in, text); ++n) {
      std::smatch m;
      if (std::regex_search(text, m, include)) out.push_back({e.path().lexically_relative(AGEWALK_SOURCE_DIR).string(), m[1], n});
    }
  }
  return out;
}

// The includes of `layer` matching `forbidden`, except in the files `allowed`.
std::vector<std::string> broken(const std::string& layer, const std::string& forbidden,
                                const std::vector<std::string>& allowed = {}) {
  const std::regex bad(forbidden);
  std::vector<std::string> out;
  for (const Include& i : includes_of(layer)) {
    bool ok = false;
    for (const std::string& a : allowed) ok = ok || i.file == a;
    if (!ok && std::regex_search(i.header, bad)) out.push_back(i.file + ":" + std::to_string(i.line) + ": " + i.header);
  }
  return out;
}

std::string lines(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += "\n  " + x;
  return s;
}

const char* kVtk = "^(vtk|QVTK)";
const char* kQt = "^(Q[A-Z]|Qt)";
const char* kOpenCv = "^opencv";

}  // namespace

TEST(Layers, EngineAndAnalysisIncludeNoToolkitAndNoLayerAbove) {
  const std::string toolkits = std::string(kVtk) + "|" + kQt + "|" + kOpenCv;
  auto e = broken("engine", toolkits + "|^(analysis|viz|qt_ui|cli)/");
  EXPECT_TRUE(e.empty()) << lines(e);
  auto a = broken("analysis", toolkits + "|^(viz|qt_ui|cli)/");
  EXPECT_TRUE(a.empty()) << lines(a);
}

TEST(Layers, VizIncludesNoQtAndTheFrontEndsStayApart) {
  auto v = broken("viz", std::string(kQt) + "|^(qt_ui|cli)/");
  EXPECT_TRUE(v.empty()) << lines(v);
  auto c = broken("cli", std::string(kQt) + "|^qt_ui/");
  EXPECT_TRUE(c.empty()) << lines(c);
  auto q = broken("qt_ui", "^cli/");
  EXPECT_TRUE(q.empty()) << lines(q);
}

TEST(Layers, OnlyTheBridgeOfTheAppIncludesVtk) {
  auto q = broken("qt_ui", kVtk, {"qt_ui/vtk_panel.cpp"});
  EXPECT_TRUE(q.empty()) << lines(q);
  // The check itself sees what it checks: the bridge does include VTK, viz does include OpenCV.
  EXPECT_FALSE(broken("qt_ui", kVtk).empty());
  EXPECT_FALSE(broken("viz", kOpenCv).empty());
}
