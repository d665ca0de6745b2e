// Build-time generator: writes an FMU's modelDescription.xml, documentation and default
// parameter file from a model's compiled variable table and texts (a ModelInfo,
// footfall/fmu/fmi_table.hpp), so the XML and the accessors in the binary cannot drift apart.
//
//   footfall_fmu_generate <2|3> <modelIdentifier> <output folder> [<model>]
// writes <out>/modelDescription.xml, <out>/documentation/{index.html,variables.txt,
// externalDependencies.txt} (index.html: the entry point FMI 2.0.x and FMI 3.0 both name in
// their FMU distribution sections; externalDependencies.txt: what the binary needs from the
// system, which FMI 2.0.x says should and FMI 3.0 says must be documented),
// <out>/resources/default_parameters.txt for <model> (one of kModels below; default
// "estimator", footfall/fmu/variables.hpp).
//
// ModelStructure: a direct-feedthrough model's outputs depend on every input (FMI 2.0 section
// 3.1.4 / 4.2.3: ScalarVariable indices; FMI 3.0 section 2.4.8: value references); a model
// without feedthrough declares dependencies="" (its outputs at t are a function of its state).
// InitialUnknowns: the outputs, depending on all inputs and exact parameters.
#include <charconv>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "footfall/fmu/fmi_table.hpp"
#include "footfall/fmu/plant_variables.hpp"
#include "footfall/fmu/variables.hpp"

namespace fs = std::filesystem;
using namespace footfall::fmu;

namespace {

std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  return std::string(buf, r.ptr);
}

std::string xml_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// SI base-unit exponents (kg, m, s, rad) of the units the table uses.
struct UnitDef {
  int kg, m, s, rad;
};
const std::map<std::string, UnitDef>& units() {
  static const std::map<std::string, UnitDef> u = {
      {"s", {0, 0, 1, 0}},    {"rad", {0, 0, 0, 1}},   {"rad/s", {0, 0, -1, 1}},
      {"N.m", {1, 2, -2, 0}}, {"m", {0, 1, 0, 0}},     {"m/s", {0, 1, -1, 0}},
      {"N", {1, 1, -2, 0}},   {"Hz", {0, 0, -1, 0}},   {"m2", {0, 2, 0, 0}},
      {"N2", {2, 2, -4, 0}},  {"m/s2", {0, 1, -2, 0}}, {"N.m.s/rad", {1, 2, -1, -1}},
      {"N/m", {1, 0, -2, 0}}, {"s/m", {0, -1, 1, 0}},
  };
  return u;
}

std::string unit_definitions(const ModelInfo& m) {
  std::ostringstream os;
  std::map<std::string, bool> used;
  for (const auto& v : m.variables) {
    if (!v.unit.empty()) used[std::string(v.unit)] = true;
  }
  os << "  <UnitDefinitions>\n";
  for (const auto& [name, _] : used) {
    const auto it = units().find(name);
    if (it == units().end()) throw std::runtime_error("unit '" + name + "' has no definition");
    const UnitDef& d = it->second;
    os << "    <Unit name=\"" << xml_escape(name) << "\"><BaseUnit";
    if (d.kg != 0) os << " kg=\"" << d.kg << "\"";
    if (d.m != 0) os << " m=\"" << d.m << "\"";
    if (d.s != 0) os << " s=\"" << d.s << "\"";
    if (d.rad != 0) os << " rad=\"" << d.rad << "\"";
    os << "/></Unit>\n";
  }
  os << "  </UnitDefinitions>\n";
  return os.str();
}

std::string start_text(const VariableDef& v, int e) {
  const double s = v.start_of(e);
  switch (v.type) {
    case VarType::kFloat64:
      return num(s);
    case VarType::kInt32:
      return std::to_string(static_cast<int>(s));
    case VarType::kBoolean:
      return s != 0.0 ? "true" : "false";
    case VarType::kString:
      return std::string(v.start_string);
  }
  return {};
}

std::string log_categories(const ModelInfo& m) {
  std::ostringstream os;
  os << "  <LogCategories>\n";
  for (int i = 0; i < kNumLogCategories; ++i) {
    os << "    <Category name=\"" << kLogCategories[i].name << "\" description=\""
       << xml_escape(m.log_descriptions[i]) << "\"/>\n";
  }
  os << "  </LogCategories>\n";
  return os.str();
}

std::string fmi2_xml(const ModelInfo& m, const std::string& id) {
  std::ostringstream os;
  const double dt = m.default_step;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
     << "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"" << id << "\" guid=\""
     << m.instantiation_token() << "\" description=\"" << xml_escape(m.description)
     << "\" generationTool=\"footfall_fmu_generate\" version=\"0.1.0\""
     << " variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">\n"
     << "  <CoSimulation modelIdentifier=\"" << id << "\" needsExecutionTool=\"false\""
     << " canHandleVariableCommunicationStepSize=\"false\" canInterpolateInputs=\"false\""
     << " maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\""
     << " canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\""
     << " canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\""
     << " providesDirectionalDerivative=\"false\"/>\n"
     << unit_definitions(m) << log_categories(m)
     << "  <DefaultExperiment startTime=\"0\" stepSize=\"" << num(dt) << "\"/>\n"
     << "  <ModelVariables>\n";
  // Direct feedthrough: the outputs depend on the inputs at the same communication point;
  // list them (ScalarVariable indices, 1-based). Otherwise on none.
  std::string input_indices;
  if (m.direct_feedthrough) {
    int i = 0;
    for (const auto& v : m.variables) {
      for (int e = 0; e < v.elements(); ++e) {
        ++i;
        if (v.causality != Causality::kInput) continue;
        if (!input_indices.empty()) input_indices += ' ';
        input_indices += std::to_string(i);
      }
    }
  }
  int index = 0;  // 1-based ScalarVariable index
  std::ostringstream outputs;
  for (const auto& v : m.variables) {
    for (int e = 0; e < v.elements(); ++e) {
      ++index;
      os << "    <!-- " << index << " -->\n"
         << "    <ScalarVariable name=\"" << xml_escape(scalar_name(v, e)) << "\" valueReference=\""
         << v.vr + static_cast<unsigned>(e) << "\" causality=\"" << causality_name(v.causality)
         << "\" variability=\"" << variability_name(v.variability) << "\"";
      if (v.causality == Causality::kParameter) os << " initial=\"exact\"";
      os << " description=\"" << xml_escape(v.description) << "\">\n      <";
      switch (v.type) {
        case VarType::kFloat64:
          os << "Real";
          break;
        case VarType::kInt32:
          os << "Integer";
          break;
        case VarType::kBoolean:
          os << "Boolean";
          break;
        case VarType::kString:
          os << "String";
          break;
      }
      if (v.has_start()) os << " start=\"" << xml_escape(start_text(v, e)) << "\"";
      if (!v.unit.empty()) os << " unit=\"" << xml_escape(v.unit) << "\"";
      os << "/>\n    </ScalarVariable>\n";
      if (v.causality == Causality::kOutput) {
        outputs << "      <Unknown index=\"" << index << "\" dependencies=\"" << input_indices
                << "\"/>\n";
      }
    }
  }
  // InitialUnknowns: the outputs again; without a dependencies attribute each depends on all
  // inputs and exact parameters (FMI 2.0 section 3.1.4), which is the case.
  std::string initial = outputs.str();
  for (std::size_t at; (at = initial.find(" dependencies=")) != std::string::npos;) {
    initial.erase(at, initial.find("\"/>", at) + 1 - at);
  }
  os << "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n"
     << outputs.str() << "    </Outputs>\n    <InitialUnknowns>\n"
     << initial << "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n";
  return os.str();
}

std::string fmi3_xml(const ModelInfo& m, const std::string& id) {
  std::ostringstream os;
  const double dt = m.default_step;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
     << "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"" << id << "\" instantiationToken=\""
     << m.instantiation_token() << "\" description=\"" << xml_escape(m.description)
     << "\" generationTool=\"footfall_fmu_generate\" version=\"0.1.0\""
     << " variableNamingConvention=\"structured\">\n"
     << "  <CoSimulation modelIdentifier=\"" << id << "\" needsExecutionTool=\"false\""
     << " canBeInstantiatedOnlyOncePerProcess=\"false\" canGetAndSetFMUState=\"true\""
     << " canSerializeFMUState=\"true\" providesDirectionalDerivatives=\"false\""
     << " providesAdjointDerivatives=\"false\" providesPerElementDependencies=\"false\""
     // No fixedInternalStepSize: the internal step is the parameter sample_period (its start
     // value is the DefaultExperiment stepSize), which an importer may set.
     << " canHandleVariableCommunicationStepSize=\"false\""
     << " maxOutputDerivativeOrder=\"0\" providesIntermediateUpdate=\"false\""
     << " mightReturnEarlyFromDoStep=\"false\" canReturnEarlyAfterIntermediateUpdate=\"false\""
     << " hasEventMode=\"false\" providesEvaluateDiscreteStates=\"false\"/>\n"
     << unit_definitions(m) << log_categories(m)
     << "  <DefaultExperiment startTime=\"0\" stepSize=\"" << num(dt) << "\"/>\n"
     << "  <ModelVariables>\n";
  // Direct feedthrough: the outputs depend on the inputs at the same communication point
  // (dependencies are value references); otherwise on none.
  std::string input_vrs;
  for (const auto& v : m.variables) {
    if (!m.direct_feedthrough || v.causality != Causality::kInput) continue;
    if (!input_vrs.empty()) input_vrs += ' ';
    input_vrs += std::to_string(v.vr);
  }
  std::ostringstream outputs, initial;
  for (const auto& v : m.variables) {
    const char* tag = "";
    switch (v.type) {
      case VarType::kFloat64:
        tag = "Float64";
        break;
      case VarType::kInt32:
        tag = "Int32";
        break;
      case VarType::kBoolean:
        tag = "Boolean";
        break;
      case VarType::kString:
        tag = "String";
        break;
    }
    os << "    <" << tag << " name=\"" << xml_escape(v.name) << "\" valueReference=\"" << v.vr
       << "\" causality=\"" << causality_name(v.causality) << "\" variability=\""
       << variability_name(v.variability) << "\"";
    if (v.causality == Causality::kParameter) os << " initial=\"exact\"";
    os << " description=\"" << xml_escape(v.description) << "\"";
    if (!v.unit.empty()) os << " unit=\"" << xml_escape(v.unit) << "\"";
    if (v.has_start() && v.type != VarType::kString) {
      os << " start=\"";
      for (int e = 0; e < v.elements(); ++e) os << (e ? " " : "") << start_text(v, e);
      os << "\"";
    }
    const bool children = v.dims[0] != 0 || v.type == VarType::kString;
    if (!children) {
      os << "/>\n";
    } else {
      os << ">\n";
      if (v.type == VarType::kString && v.has_start())
        os << "      <Start value=\"" << xml_escape(v.start_string) << "\"/>\n";
      for (int d : v.dims) {
        if (d != 0) os << "      <Dimension start=\"" << d << "\"/>\n";
      }
      os << "    </" << tag << ">\n";
    }
    if (v.causality == Causality::kOutput) {
      outputs << "    <Output valueReference=\"" << v.vr << "\" dependencies=\"" << input_vrs
              << "\"/>\n";
      initial << "    <InitialUnknown valueReference=\"" << v.vr << "\"/>\n";
    }
  }
  os << "  </ModelVariables>\n  <ModelStructure>\n"
     << outputs.str() << initial.str() << "  </ModelStructure>\n</fmiModelDescription>\n";
  return os.str();
}

std::string variables_text(const ModelInfo& m, int version) {
  std::ostringstream os;
  os << m.title << " (FMI " << version << ".0 co-simulation): variables\n"
     << "Generated from " << m.table_source << ".\n\n"
     << m.conventions << "\n";
  if (version == 2) {
    os << "FMI 2 has no arrays: a row of n elements is n scalars name[0] .. name[n-1]\n"
       << "(f_hat_W[leg,axis] for the 4 x 3 force), value references vr .. vr + n - 1.\n\n";
  } else {
    os << "FMI 3: arrays (Dimension) as listed; one value reference per array.\n\n";
  }
  os << "vr    name                      causality    variability  type     dims   unit   start  "
        "description\n";
  for (const auto& v : m.variables) {
    std::string dims = v.dims[0] == 0 ? "1"
                       : v.dims[1] == 0
                           ? std::to_string(v.dims[0])
                           : std::to_string(v.dims[0]) + "x" + std::to_string(v.dims[1]);
    std::string start = "-";
    if (v.has_start())
      start = v.type == VarType::kString ? std::string(v.start_string) : start_text(v, 0);
    if (v.starts != nullptr) {
      start.clear();
      for (int e = 0; e < v.elements(); ++e) {
        if (e != 0) start.push_back(',');
        start.append(start_text(v, e));
      }
    }
    const char* type = v.type == VarType::kFloat64   ? (version == 2 ? "Real" : "Float64")
                       : v.type == VarType::kInt32   ? (version == 2 ? "Integer" : "Int32")
                       : v.type == VarType::kBoolean ? "Boolean"
                                                     : "String";
    char line[512];
    std::snprintf(line, sizeof line, "%-5u %-25s %-12s %-12s %-8s %-6s %-6s %-6s ", v.vr,
                  std::string(v.name).c_str(), std::string(causality_name(v.causality)).c_str(),
                  std::string(variability_name(v.variability)).c_str(), type, dims.c_str(),
                  v.unit.empty() ? "-" : std::string(v.unit).c_str(), start.c_str());
    os << line << v.description << "\n";
  }
  return os.str();
}

std::string html(const ModelInfo& m, int version) {
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << xml_escape(m.title)
     << "</title></head><body>\n<h1>" << xml_escape(m.title) << " (FMI " << version
     << ".0 co-simulation)</h1>\n<p>" << xml_escape(m.description) << "</p>\n<pre>"
     << xml_escape(variables_text(m, version)) << "</pre>\n</body></html>\n";
  return os.str();
}

std::string default_parameters(const ModelInfo& m) {
  std::ostringstream os;
  os << "# Default parameters of the " << m.title << " (the start values of the\n"
     << "# parameters in modelDescription.xml). name = value [unit]\n";
  for (const auto& v : m.variables) {
    if (v.causality != Causality::kParameter) continue;
    os << v.name << " = "
       << (v.type == VarType::kString ? std::string(v.start_string) : start_text(v, 0));
    if (!v.unit.empty()) os << " [" << v.unit << "]";
    os << "\n";
  }
  return os.str();
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream f(p, std::ios::binary);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + p.string());
}

// The models this generator knows, by the name given on the command line.
const std::map<std::string, const ModelInfo& (*)()>& models() {
  static const std::map<std::string, const ModelInfo& (*)()> m = {
      {"estimator", &estimator_model_info},
      {"plant", &plant_model_info},
  };
  return m;
}

}  // namespace

// The base system libraries the binary loads (everything else it needs is bundled beside it
// with run path $ORIGIN; tests/fmu/self_contained_test.cpp checks the binary against this list).
std::string external_dependencies(int version) {
  std::string s = "External dependencies of this FMU's binary (";
  s += version == 2 ? "binaries/linux64" : "binaries/x86_64-linux";
  s += ")\n\n"
       "It loads these libraries of the system (64-bit x86 Linux with glibc), and nothing else\n"
       "from outside the FMU: every other library it needs is in its binaries folder, found by\n"
       "the run path $ORIGIN.\n\n"
       "  ld-linux-x86-64.so.2   the dynamic loader\n"
       "  libc.so.6              glibc 2.34 or later\n"
       "  libm.so.6              glibc's math library\n"
       "  libstdc++.so.6         the GNU C++ runtime of GCC 12 or later (e.g. Debian 12)\n"
       "  libgcc_s.so.1          GCC's support library\n\n"
       "No files, servers or licenses are needed; the robot model and default parameters are in\n"
       "resources/.\n";
  return s;
}

int main(int argc, char** argv) {
  try {
    const std::string model = argc == 5 ? argv[4] : "estimator";
    if ((argc != 4 && argc != 5) || (std::string(argv[1]) != "2" && std::string(argv[1]) != "3") ||
        models().count(model) == 0) {
      std::cerr << "usage: footfall_fmu_generate <2|3> <modelIdentifier> <output folder> "
                   "[<model>]\n  <model>: one of";
      for (const auto& [name, _] : models()) std::cerr << " " << name;
      std::cerr << " (default estimator)\n";
      return 2;
    }
    const ModelInfo& m = models().at(model)();
    const int version = std::stoi(argv[1]);
    const std::string id = argv[2];
    const fs::path out = argv[3];
    write(out / "modelDescription.xml", version == 2 ? fmi2_xml(m, id) : fmi3_xml(m, id));
    write(out / "documentation" / "index.html", html(m, version));
    write(out / "documentation" / "externalDependencies.txt", external_dependencies(version));
    write(out / "documentation" / "variables.txt", variables_text(m, version));
    write(out / "resources" / "default_parameters.txt", default_parameters(m));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "footfall_fmu_generate: " << e.what() << "\n";
    return 1;
  }
}
