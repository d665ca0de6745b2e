// The .fmu archives against the standards' text, read with libzip and plain text matching,
// independently of footfall's importer (a packaging error shared by the exporter and the
// importer went unnoticed before: both used the FMI 3 platform folder for FMI 2):
//  * FMI 2.0.x section 2.3: the 64-bit Linux binary is binaries/linux64/<modelIdentifier>.so.
//  * FMI 3.0 section 2.5.1.4: binaries/<platform tuple>/, x86_64-linux for 64-bit Linux.
//  * Both: modelDescription.xml at the archive root, fmiVersion "2.0" / "3.0".
//  * ModelStructure (FMI 2.0 section 3.1.4, FMI 3.0 section 2.4.8): every output is listed,
//    with the inputs it depends on at the same communication point (the estimator: all of
//    them, direct feedthrough; the plant: none, declared as an empty list); FMI 2 by 1-based
//    ScalarVariable index, FMI 3 by value reference. FMI 3 declares no fixedInternalStepSize (the
//    step is the parameter sample_period).
// And the importer looks where the standard says, per version: an FMU laid out with the other
// version's folder is refused with a message naming the path it looked for.
#include <gtest/gtest.h>
#include <zip.h>

#include <unistd.h>

#include <filesystem>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fmu_test_util.hpp"

namespace footfall::fmu {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> zip_entries(const std::string& path) {
  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_RDONLY, &err);
  EXPECT_NE(z, nullptr) << path;
  std::vector<std::string> names;
  if (z == nullptr) return names;
  const zip_int64_t n = zip_get_num_entries(z, 0);
  for (zip_int64_t i = 0; i < n; ++i) names.emplace_back(zip_get_name(z, i, 0));
  zip_close(z);
  return names;
}

std::string zip_text(const std::string& path, const std::string& entry) {
  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_RDONLY, &err);
  if (z == nullptr) return {};
  std::string text;
  zip_stat_t st;
  if (zip_stat(z, entry.c_str(), 0, &st) == 0) {
    zip_file_t* f = zip_fopen(z, entry.c_str(), 0);
    text.resize(st.size);
    if (f != nullptr) {
      zip_fread(f, text.data(), st.size);
      zip_fclose(f);
    }
  }
  zip_close(z);
  return text;
}

// Plain text matching (no <regex>: GCC 12's regex trips -Wmaybe-uninitialized in the
// sanitizer build).
std::string attr(const std::string& element, const std::string& name) {
  const std::string key = " " + name + "=\"";
  std::size_t p = element.find(key);
  if (p == std::string::npos) return {};
  p += key.size();
  return element.substr(p, element.find('"', p) - p);
}

// Every start tag <tag ...> (the tag followed by white space).
std::vector<std::string> elements(const std::string& xml, const std::string& tag) {
  std::vector<std::string> out;
  const std::string open = "<" + tag;
  for (std::size_t p = 0; (p = xml.find(open, p)) != std::string::npos;) {
    const char next = p + open.size() < xml.size() ? xml[p + open.size()] : '\0';
    if (next != ' ' && next != '\n' && next != '\t') {
      p += open.size();
      continue;
    }
    const std::size_t end = xml.find('>', p);
    out.push_back(xml.substr(p, end - p + 1));
    p = end;
  }
  return out;
}

// The structured naming convention (FMI 2.0 section 2.2.9, FMI 3.0 section 2.4.7.5): a
// name is B-name [arrayIndices] {"." B-name [arrayIndices]}, B-name = nondigit {digit |
// nondigit} (nondigit: a letter or "_"), arrayIndices = "[" unsignedInteger {"," unsignedInteger}
// "]" (quoted names and der(.) are not used by footfall). A dot makes b a component of a.
bool is_b_name_char(char c, bool first) {
  const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  return first ? letter : letter || (c >= '0' && c <= '9');
}

bool is_structured_name(const std::string& n) {
  std::size_t i = 0;
  while (true) {
    if (i >= n.size() || !is_b_name_char(n[i], true)) return false;
    while (i < n.size() && is_b_name_char(n[i], false)) ++i;
    if (i < n.size() && n[i] == '[') {
      do {
        ++i;
        const std::size_t digits = i;
        while (i < n.size() && n[i] >= '0' && n[i] <= '9') ++i;
        if (i == digits) return false;
      } while (i < n.size() && n[i] == ',');
      if (i >= n.size() || n[i] != ']') return false;
      ++i;
    }
    if (i == n.size()) return true;
    if (n[i] != '.') return false;
    ++i;
  }
}

// The name attributes of the elements inside <ModelVariables>.
std::vector<std::string> variable_names(const std::string& xml) {
  const std::size_t b = xml.find("<ModelVariables>");
  const std::size_t e = xml.find("</ModelVariables>");
  std::vector<std::string> names;
  if (b == std::string::npos || e == std::string::npos) return names;
  const std::string body = xml.substr(b, e - b);
  for (std::size_t p = 0; (p = body.find(" name=\"", p)) != std::string::npos;) {
    p += 7;
    names.push_back(body.substr(p, body.find('"', p) - p));
  }
  return names;
}

struct Expected {
  int version;
  const char* id;
  const char* platform;
  const char* path;
  std::size_t inputs;  // input scalars (FMI 2) or rows (FMI 3)
  bool feedthrough;    // every output depends on every input at the same point; else on none
};
// The estimator: 12 x 3 joint signals, quat 4, w_B 3, p_WB 3, v_WB 3, s_phi 4, phi 4, f_B 3
// (the accelerometer): 60 scalars in 10 rows, direct feedthrough. The plant: tau_joint (12
// scalars, 1 row); its outputs are its state's sample (no feedthrough).
const Expected kFmus[] = {
    {2, "footfall_estimator", "linux64", FOOTFALL_FMU2_PATH, 60, true},
    {3, "footfall_estimator_fmi3", "x86_64-linux", FOOTFALL_FMU3_PATH, 10, true},
    {2, "footfall_plant", "linux64", FOOTFALL_PLANT_FMU2_PATH, 12, false},
    {3, "footfall_plant_fmi3", "x86_64-linux", FOOTFALL_PLANT_FMU3_PATH, 1, false}};

class Layout : public ::testing::TestWithParam<Expected> {};

TEST_P(Layout, BinaryFolderIsTheStandardsPlatformName) {
  const Expected e = GetParam();
  const std::string path = e.path;
  const auto names = zip_entries(path);
  const std::set<std::string> have(names.begin(), names.end());
  EXPECT_TRUE(have.count("modelDescription.xml")) << path;
  const std::string bin = std::string("binaries/") + e.platform + "/" + e.id + ".so";
  EXPECT_TRUE(have.count(bin)) << path << " has no " << bin;
  for (const std::string& n : names) {
    if (n.rfind("binaries/", 0) != 0 || n == "binaries/") continue;
    EXPECT_EQ(n.rfind(std::string("binaries/") + e.platform + "/", 0), 0u)
        << path << ": " << n << " is outside binaries/" << e.platform << "/";
  }
  const std::string xml = zip_text(path, "modelDescription.xml");
  const auto root = elements(xml, "fmiModelDescription");
  ASSERT_EQ(root.size(), 1u);
  EXPECT_EQ(attr(root[0], "fmiVersion"), e.version == 2 ? "2.0" : "3.0");
  const auto cs = elements(xml, "CoSimulation");
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(attr(cs[0], "modelIdentifier"), e.id);
}

TEST_P(Layout, OutputsDeclareTheirDirectFeedthroughFromTheInputs) {
  const Expected e = GetParam();
  const std::string xml = zip_text(e.path, "modelDescription.xml");
  const std::string vars = xml.substr(xml.find("<ModelVariables>"),
                                      xml.find("</ModelVariables>") - xml.find("<ModelVariables>"));
  std::set<std::string> inputs, outputs;  // FMI 2: 1-based indices; FMI 3: value references
  if (e.version == 2) {
    const auto sv = elements(vars, "ScalarVariable");
    for (std::size_t i = 0; i < sv.size(); ++i) {
      const std::string c = attr(sv[i], "causality");
      if (c == "input") inputs.insert(std::to_string(i + 1));
      if (c == "output") outputs.insert(std::to_string(i + 1));
    }
  } else {
    for (const char* tag : {"Float64", "Int32", "Boolean", "String"}) {
      for (const std::string& v : elements(vars, tag)) {
        const std::string c = attr(v, "causality");
        if (c == "input") inputs.insert(attr(v, "valueReference"));
        if (c == "output") outputs.insert(attr(v, "valueReference"));
      }
    }
  }
  ASSERT_EQ(inputs.size(), e.inputs);
  const std::string structure = xml.substr(xml.find("<ModelStructure>"));
  const std::string block =
      e.version == 2 ? structure.substr(0, structure.find("</Outputs>")) : structure;
  std::set<std::string> listed;
  for (const std::string& u : elements(block, e.version == 2 ? "Unknown" : "Output")) {
    const std::string who = attr(u, e.version == 2 ? "index" : "valueReference");
    listed.insert(who);
    std::istringstream deps(attr(u, "dependencies"));
    std::set<std::string> d{std::istream_iterator<std::string>(deps), {}};
    // dependencies="" (present and empty): depends on no input (FMI 2.0 section 3.1.4, FMI 3.0
    // section 2.4.8); absent: on all of them. The estimator lists them all.
    if (e.feedthrough) {
      EXPECT_EQ(d, inputs) << "output " << who << " should depend on every input";
    } else {
      EXPECT_NE(u.find(" dependencies=\"\""), std::string::npos)
          << "output " << who << " should declare that it depends on no input: " << u;
    }
  }
  EXPECT_EQ(listed, outputs);
  if (e.version == 3) {
    EXPECT_EQ(attr(elements(xml, "CoSimulation")[0], "fixedInternalStepSize"), "");
  }
}

// A copy of the FMU with its binary folder renamed to the other version's platform name.
std::string misplaced_copy(const Expected& e, const fs::path& dir) {
  const fs::path copy = dir / (std::string(e.id) + "_misplaced.fmu");
  fs::copy_file(e.path, copy, fs::copy_options::overwrite_existing);
  const std::string wrong = e.version == 2 ? "x86_64-linux" : "linux64";
  int err = 0;
  zip_t* z = zip_open(copy.c_str(), 0, &err);
  EXPECT_NE(z, nullptr);
  const std::string right = std::string("binaries/") + e.platform + "/";
  const zip_int64_t n = zip_get_num_entries(z, 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    const std::string name = zip_get_name(z, i, 0);
    if (name.rfind(right, 0) == 0) {
      const std::string renamed = "binaries/" + wrong + "/" + name.substr(right.size());
      EXPECT_EQ(zip_file_rename(z, static_cast<zip_uint64_t>(i), renamed.c_str(), 0), 0);
    }
  }
  EXPECT_EQ(zip_close(z), 0);
  return copy.string();
}

TEST_P(Layout, ImporterRefusesTheOtherVersionsFolderNamingThePath) {
  const Expected e = GetParam();
  const fs::path dir = fs::temp_directory_path() /
                       ("footfall_layout_test_" + std::to_string(::getpid()) + "_" + e.id);
  fs::create_directories(dir);
  const std::string copy = misplaced_copy(e, dir);
  try {
    const Fmu fmu(copy);
    ADD_FAILURE() << "the importer loaded " << copy;
  } catch (const FmuError& err) {
    const std::string expected = std::string("binaries/") + e.platform + "/" + e.id + ".so";
    EXPECT_NE(std::string(err.what()).find(expected), std::string::npos) << err.what();
  }
  EXPECT_NO_THROW(Fmu(e.path));  // the standard layout loads
  fs::remove_all(dir);
}

// Every FMU declares variableNamingConvention="structured"; every variable name must follow
// that grammar (the standard's EBNF, above), be unique, and not be both a value and a
// component's parent ("a" and "a.b"), which structured importers (Modelica tools) map to
// records. The estimator's parameters are named "height.variance", "force_map.sigma_valid".
TEST_P(Layout, VariableNamesFollowTheStructuredNamingConvention) {
  const Expected e = GetParam();
  const std::string xml = zip_text(e.path, "modelDescription.xml");
  const auto root = elements(xml, "fmiModelDescription");
  ASSERT_EQ(root.size(), 1u);
  ASSERT_EQ(attr(root[0], "variableNamingConvention"), "structured");
  const std::vector<std::string> names = variable_names(xml);
  ASSERT_GT(names.size(), 10u);
  std::set<std::string> seen;
  for (const std::string& n : names) {
    EXPECT_TRUE(is_structured_name(n)) << e.path << ": '" << n << "'";
    EXPECT_TRUE(seen.insert(n).second) << e.path << ": duplicate '" << n << "'";
  }
  for (const std::string& n : names) {
    for (std::size_t dot = n.find('.'); dot != std::string::npos; dot = n.find('.', dot + 1))
      EXPECT_EQ(seen.count(n.substr(0, dot)), 0u) << e.path << ": '" << n.substr(0, dot)
                                                  << "' is a variable and the parent of '" << n << "'";
  }
  // The grammar check can fail (guards against a vacuous test).
  EXPECT_FALSE(is_structured_name("height..variance"));
  EXPECT_FALSE(is_structured_name("1x"));
  EXPECT_FALSE(is_structured_name("q[]"));
  EXPECT_TRUE(is_structured_name("f_hat_W[3,2]"));
}

INSTANTIATE_TEST_SUITE_P(Fmi, Layout, ::testing::ValuesIn(kFmus),
                         [](const auto& info) { return std::string(info.param.id); });

}  // namespace
}  // namespace footfall::fmu

