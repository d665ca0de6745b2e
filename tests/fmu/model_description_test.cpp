// modelDescription.xml of the four FMUs (estimator and plant, FMI 2 and 3), read back with the
// importer's parser, against the compiled variable table: every variable's name, value reference,
// type, causality, variability, unit, start value and dimensions; nothing extra; the output list;
// the capability flags; the token the binary checks at instantiation.
#include <gtest/gtest.h>

#include <charconv>
#include <map>
#include <set>
#include <sstream>

#include "fmu_test_util.hpp"
#include "footfall/fmu/plant_variables.hpp"
#include "footfall/fmu/variables.hpp"

namespace footfall::fmu {
namespace {

std::string type_name(VarType t, int version) {
  switch (t) {
    case VarType::kFloat64:
      return version == 2 ? "Real" : "Float64";
    case VarType::kInt32:
      return version == 2 ? "Integer" : "Int32";
    case VarType::kBoolean:
      return "Boolean";
    case VarType::kString:
      return "String";
  }
  return "?";
}

// The start attribute's element e as the table's double (Booleans: true/false).
double start_element(const ModelVariable& mv, VarType type, int e) {
  std::istringstream is(mv.start);
  std::string tok;
  for (int i = 0; i <= e; ++i) is >> tok;
  if (type == VarType::kBoolean) return tok == "true" ? 1.0 : 0.0;
  double v = 0.0;
  std::from_chars(tok.data(), tok.data() + tok.size(), v);
  return v;
}

// One FMU and the model it must describe.
struct Case {
  int version;
  const char* path;
  const char* id;
  const ModelInfo& (*info)();
};
const Case kCases[] = {{2, FOOTFALL_FMU2_PATH, "footfall_estimator", &estimator_model_info},
                       {3, FOOTFALL_FMU3_PATH, "footfall_estimator_fmi3", &estimator_model_info},
                       {2, FOOTFALL_PLANT_FMU2_PATH, "footfall_plant", &plant_model_info},
                       {3, FOOTFALL_PLANT_FMU3_PATH, "footfall_plant_fmi3", &plant_model_info}};

class ModelDescriptionTest : public ::testing::TestWithParam<Case> {};

TEST_P(ModelDescriptionTest, MatchesTheCompiledTable) {
  const int version = GetParam().version;
  const ModelInfo& info = GetParam().info();
  const Fmu fmu(GetParam().path);
  const ModelDescription& md = fmu.description();
  EXPECT_EQ(md.fmi_version, version);
  EXPECT_EQ(md.model_identifier, GetParam().id);
  EXPECT_EQ(md.token, info.instantiation_token());
  EXPECT_TRUE(md.can_get_and_set_state);
  EXPECT_TRUE(md.can_serialize_state);
  EXPECT_FALSE(md.can_handle_variable_step);
  EXPECT_EQ(md.default_step, info.default_step);

  std::size_t expected_count = 0;
  std::set<std::uint32_t> expected_outputs;
  for (const VariableDef& v : info.variables) {
    const int rows = version == 2 ? v.elements() : 1;
    for (int e = 0; e < rows; ++e) {
      ++expected_count;
      const std::string name = version == 2 ? scalar_name(v, e) : std::string(v.name);
      SCOPED_TRACE(name);
      const ModelVariable* mv = md.find(name);
      ASSERT_NE(mv, nullptr);
      EXPECT_EQ(mv->vr, v.vr + static_cast<std::uint32_t>(e));
      EXPECT_EQ(mv->type, type_name(v.type, version));
      EXPECT_EQ(mv->causality, causality_name(v.causality));
      EXPECT_EQ(mv->variability, variability_name(v.variability));
      EXPECT_EQ(mv->unit, v.unit);
      EXPECT_EQ(mv->has_start, v.has_start());
      if (version == 3) {
        std::vector<std::size_t> dims;
        for (int d : v.dims) {
          if (d != 0) dims.push_back(static_cast<std::size_t>(d));
        }
        EXPECT_EQ(mv->dims, dims);
      } else {
        EXPECT_TRUE(mv->dims.empty());
      }
      if (v.has_start()) {
        if (v.type == VarType::kString) {
          EXPECT_EQ(mv->start, v.start_string);
        } else {
          const int n = version == 2 ? 1 : v.elements();
          for (int k = 0; k < n; ++k) {
            const int element = version == 2 ? e : k;
            EXPECT_EQ(start_element(*mv, v.type, k), v.start_of(element)) << "element " << element;
          }
        }
      }
      if (v.causality == Causality::kOutput) expected_outputs.insert(mv->vr);
    }
  }
  EXPECT_EQ(md.variables.size(), expected_count) << "the XML has variables the table does not";
  EXPECT_EQ(std::set<std::uint32_t>(md.output_vrs.begin(), md.output_vrs.end()), expected_outputs);
  EXPECT_EQ(md.output_vrs.size(), expected_outputs.size());
  // Value references are unique.
  std::set<std::uint32_t> vrs;
  for (const auto& mv : md.variables) EXPECT_TRUE(vrs.insert(mv.vr).second) << mv.name;
  // The log categories the binary uses are declared.
  for (const char* c : {"logEvents", "logCalls", "logStatusWarning", "logStatusError"}) {
    EXPECT_NE(std::find(md.log_categories.begin(), md.log_categories.end(), c),
              md.log_categories.end())
        << c;
  }
}

TEST_P(ModelDescriptionTest, FmuHoldsResourcesAndDocumentation) {
  const Fmu fmu(GetParam().path);
  namespace fs = std::filesystem;
  const fs::path dir = fmu.unpacked_dir();
  EXPECT_TRUE(fs::exists(dir / "resources" / "cheetah3.urdf"));
  EXPECT_TRUE(fs::exists(dir / "resources" / "default_parameters.txt"));
  EXPECT_TRUE(fs::exists(dir / "documentation" / "variables.txt"));
  // The documentation's entry point is documentation/index.html in both standards' FMU
  // distribution sections (FMI 2.0.x section 2.3, FMI 3.0 section 2.5; _main.html was FMI
  // 1.0's name), and external dependencies are documented in externalDependencies.txt there.
  EXPECT_TRUE(fs::exists(dir / "documentation" / "index.html"));
  EXPECT_FALSE(fs::exists(dir / "documentation" / "_main.html"));
  EXPECT_TRUE(fs::exists(dir / "documentation" / "externalDependencies.txt"));
  EXPECT_TRUE(fs::exists(fmu.binary_path()));
}

INSTANTIATE_TEST_SUITE_P(Fmi, ModelDescriptionTest, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.id); });

TEST(XmlReader, ParsesAttributesEntitiesAndComments) {
  const XmlElement e = parse_xml(
      "<?xml version=\"1.0\"?>\n<!-- c --><a x='1' y=\"&lt;&amp;&#65;&#x42;\"><b/><!-- d --><c "
      "z=\"2\">text</c></a>");
  EXPECT_EQ(e.name, "a");
  ASSERT_NE(e.attribute("y"), nullptr);
  EXPECT_EQ(*e.attribute("y"), "<&AB");
  ASSERT_EQ(e.children.size(), 2u);
  EXPECT_EQ(*e.child("c")->attribute("z"), "2");
}

TEST(XmlReader, RejectsMalformedInputWithTheLine) {
  try {
    parse_xml("<a>\n<b></a>");
    FAIL() << "no exception";
  } catch (const FmuError& e) {
    EXPECT_NE(std::string(e.what()).find("closes <b>"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_xml("<a x=1/>"), FmuError);
  EXPECT_THROW(parse_xml("<a>"), FmuError);
  EXPECT_THROW(parse_model_description("<fmiModelDescription fmiVersion=\"1.0\"/>"), FmuError);
}

TEST(Importer, MissingFileNamesIt) {
  try {
    Fmu fmu("/nonexistent/x.fmu");
    FAIL();
  } catch (const FmuError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.fmu"), std::string::npos);
  }
}

TEST(Importer, UnknownVariableNameIsNamedInTheError) {
  const Fmu fmu(test::fmu_path(3));
  try {
    (void)fmu.description().variable("q_joint[3]");  // FMI 3 has the array only
    FAIL();
  } catch (const FmuError& e) {
    EXPECT_NE(std::string(e.what()).find("'q_joint[3]'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace footfall::fmu
