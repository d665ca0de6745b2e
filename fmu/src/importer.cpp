#include "footfall/fmu/importer.hpp"

#include <dlfcn.h>
#include <stdlib.h>
#include <zip.h>

#include <cctype>
#include <cstdarg>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "footfall/fmu/footfall_fmi2.h"
#include "footfall/fmu/footfall_fmi3.h"

namespace fs = std::filesystem;

namespace footfall::fmu {

// ---------------------------------------------------------------- model description

std::size_t ModelVariable::elements() const {
  std::size_t n = 1;
  for (auto d : dims) n *= d;
  return n;
}

const ModelVariable* ModelDescription::find(std::string_view name) const {
  for (const auto& v : variables) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

const ModelVariable& ModelDescription::variable(std::string_view name) const {
  const ModelVariable* v = find(name);
  if (v == nullptr) {
    throw FmuError("FMU '" + model_name + "' (FMI " + std::to_string(fmi_version) +
                   "): no variable named '" + std::string(name) + "'");
  }
  return *v;
}

namespace {

std::string attr_or(const XmlElement& e, std::string_view key, const std::string& fallback = {}) {
  const std::string* a = e.attribute(key);
  return a != nullptr ? *a : fallback;
}

std::uint32_t parse_u32(const std::string& s, const std::string& what) {
  try {
    std::size_t used = 0;
    const unsigned long v = std::stoul(s, &used);
    if (used != s.size() || v > 0xffffffffu) throw std::invalid_argument(s);
    return static_cast<std::uint32_t>(v);
  } catch (const std::exception&) {
    throw FmuError("modelDescription.xml: " + what + " = '" + s + "' is not an unsigned integer");
  }
}

double parse_double(const std::string& s, const std::string& what) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size()) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw FmuError("modelDescription.xml: " + what + " = '" + s + "' is not a number");
  }
}

}  // namespace

ModelDescription parse_model_description(std::string_view xml) {
  const XmlElement root = parse_xml(xml);
  if (root.name != "fmiModelDescription") {
    throw FmuError("modelDescription.xml: root element is <" + root.name +
                   ">, not <fmiModelDescription>");
  }
  ModelDescription md;
  const std::string version = attr_or(root, "fmiVersion");
  if (version == "2.0") md.fmi_version = 2;
  else if (version.rfind("3.", 0) == 0) md.fmi_version = 3;
  else throw FmuError("modelDescription.xml: unsupported fmiVersion '" + version + "'");
  md.model_name = attr_or(root, "modelName");
  md.token = attr_or(root, md.fmi_version == 2 ? "guid" : "instantiationToken");
  const XmlElement* cs = root.child("CoSimulation");
  if (cs == nullptr) throw FmuError("modelDescription.xml: no <CoSimulation> element (not a co-simulation FMU)");
  md.model_identifier = attr_or(*cs, "modelIdentifier");
  if (md.model_identifier.empty()) throw FmuError("modelDescription.xml: CoSimulation has no modelIdentifier");
  md.can_get_and_set_state =
      attr_or(*cs, md.fmi_version == 2 ? "canGetAndSetFMUstate" : "canGetAndSetFMUState") == "true";
  md.can_serialize_state =
      attr_or(*cs, md.fmi_version == 2 ? "canSerializeFMUstate" : "canSerializeFMUState") == "true";
  md.can_handle_variable_step = attr_or(*cs, "canHandleVariableCommunicationStepSize") == "true";
  if (const XmlElement* de = root.child("DefaultExperiment")) {
    if (const std::string* s = de->attribute("stepSize")) md.default_step = parse_double(*s, "stepSize");
  }
  if (const XmlElement* lc = root.child("LogCategories")) {
    for (const auto& c : lc->children) md.log_categories.push_back(attr_or(c, "name"));
  }
  const XmlElement* mv = root.child("ModelVariables");
  if (mv == nullptr) throw FmuError("modelDescription.xml: no <ModelVariables>");
  for (const auto& e : mv->children) {
    ModelVariable v;
    v.name = attr_or(e, "name");
    const std::string ctx = "variable '" + v.name + "'";
    v.vr = parse_u32(attr_or(e, "valueReference"), ctx + " valueReference");
    v.causality = attr_or(e, "causality", "local");
    v.variability = attr_or(e, "variability");
    v.initial = attr_or(e, "initial");
    v.unit = attr_or(e, "unit");
    if (md.fmi_version == 2) {
      if (e.name != "ScalarVariable") throw FmuError("modelDescription.xml: unexpected <" + e.name + "> in ModelVariables");
      if (e.children.empty()) throw FmuError("modelDescription.xml: " + ctx + " has no type element");
      const XmlElement& t = e.children.front();
      v.type = t.name;
      if (const std::string* s = t.attribute("start")) {
        v.start = *s;
        v.has_start = true;
      }
      if (v.unit.empty()) v.unit = attr_or(t, "unit");
    } else {
      v.type = e.name;
      if (const std::string* s = e.attribute("start")) {
        v.start = *s;
        v.has_start = true;
      }
      for (const auto& c : e.children) {
        if (c.name == "Dimension") {
          v.dims.push_back(parse_u32(attr_or(c, "start"), ctx + " Dimension start"));
        } else if (c.name == "Start") {
          v.start = attr_or(c, "value");
          v.has_start = true;
        }
      }
    }
    if (md.find(v.name) != nullptr) throw FmuError("modelDescription.xml: duplicate variable name '" + v.name + "'");
    md.variables.push_back(std::move(v));
  }
  if (const XmlElement* ms = root.child("ModelStructure")) {
    if (md.fmi_version == 2) {
      if (const XmlElement* outs = ms->child("Outputs")) {
        for (const auto& u : outs->children) {
          const std::uint32_t index = parse_u32(attr_or(u, "index"), "Outputs Unknown index");
          if (index == 0 || index > md.variables.size())
            throw FmuError("modelDescription.xml: Outputs index " + std::to_string(index) + " out of range");
          md.output_vrs.push_back(md.variables[index - 1].vr);
        }
      }
    } else {
      for (const auto& u : ms->children) {
        if (u.name == "Output") md.output_vrs.push_back(parse_u32(attr_or(u, "valueReference"), "Output valueReference"));
      }
    }
  }
  return md;
}

// ---------------------------------------------------------------- Fmu

namespace {

// The concatenation of the parts (one allocation; no temporaries).
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  (s.append(std::string_view(parts)), ...);
  return s;
}

void unzip(const std::string& zip_path, const fs::path& dest) {
  int err = 0;
  zip_t* z = zip_open(zip_path.c_str(), ZIP_RDONLY, &err);
  if (z == nullptr) {
    zip_error_t ze;
    zip_error_init_with_code(&ze, err);
    const std::string msg = zip_error_strerror(&ze);
    zip_error_fini(&ze);
    throw FmuError("cannot open FMU '" + zip_path + "': " + msg);
  }
  struct Closer {
    zip_t* z;
    ~Closer() { zip_discard(z); }
  } closer{z};
  const zip_int64_t n = zip_get_num_entries(z, 0);
  std::vector<char> buf(1 << 16);
  for (zip_int64_t i = 0; i < n; ++i) {
    const char* name = zip_get_name(z, static_cast<zip_uint64_t>(i), 0);
    if (name == nullptr) throw FmuError(cat("FMU '", zip_path, "': unreadable entry name"));
    const std::string entry(name);
    const fs::path rel = fs::path(entry).lexically_normal();
    if (entry.empty() || rel.is_absolute() || (!rel.empty() && *rel.begin() == "..")) {
      throw FmuError(cat("FMU '", zip_path, "': entry '", entry, "' points outside the archive"));
    }
    const fs::path out = dest / rel;
    if (entry.back() == '/') {
      fs::create_directories(out);
      continue;
    }
    fs::create_directories(out.parent_path());
    zip_file_t* f = zip_fopen_index(z, static_cast<zip_uint64_t>(i), 0);
    if (f == nullptr) throw FmuError(cat("FMU '", zip_path, "': cannot read entry '", entry, "'"));
    std::ofstream os(out, std::ios::binary);
    zip_int64_t got = 0;
    while ((got = zip_fread(f, buf.data(), buf.size())) > 0) os.write(buf.data(), got);
    zip_fclose(f);
    if (got < 0 || !os) throw FmuError(cat("FMU '", zip_path, "': cannot extract '", entry, "'"));
  }
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw FmuError("cannot read " + p.string());
  std::ostringstream os;
  os << f.rdbuf();
  return os.str();
}

std::string file_uri(const std::string& path) {
  std::string out = "file://";
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

}  // namespace

Fmu::Fmu(const std::string& fmu_path) : path_(fmu_path) {
  std::string templ = (fs::temp_directory_path() / "footfall_fmu_XXXXXX").string();
  if (mkdtemp(templ.data()) == nullptr) throw FmuError("cannot create a temporary folder for " + fmu_path);
  dir_ = templ;
  try {
    unzip(fmu_path, dir_);
    const fs::path mdp = fs::path(dir_) / "modelDescription.xml";
    if (!fs::exists(mdp)) throw FmuError("FMU '" + fmu_path + "' has no modelDescription.xml");
    try {
      md_ = parse_model_description(read_text(mdp));
    } catch (const FmuError& e) {
      throw FmuError("FMU '" + fmu_path + "': " + e.what());
    }
    const std::string bin = binary_path();
    if (!fs::exists(bin)) {
      throw FmuError("FMU '" + fmu_path + "' has no binary for this platform: FMI " +
                     std::to_string(md_.fmi_version) + ".0 puts it at binaries/" +
                     std::string(platform_folder(md_.fmi_version)) + "/" +
                     md_.model_identifier + ".so (looked for " + bin + ")");
    }
    lib_ = dlopen(bin.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (lib_ == nullptr) {
      const char* e = dlerror();
      throw FmuError("FMU '" + fmu_path + "': dlopen failed: " + std::string(e ? e : "?"));
    }
  } catch (...) {
    std::error_code ec;
    fs::remove_all(dir_, ec);
    throw;
  }
}

Fmu::~Fmu() {
  if (lib_ != nullptr) dlclose(lib_);
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

std::string_view platform_folder(int fmi_version) {
  // FMI 2.0.x section 2.3 (linux64) and FMI 3.0 section 2.5.1.4 (platform tuple x86_64-linux).
  return fmi_version == 2 ? "linux64" : "x86_64-linux";
}

std::string Fmu::binary_path() const {
  return (fs::path(dir_) / "binaries" / std::string(platform_folder(md_.fmi_version)) /
          (md_.model_identifier + ".so"))
      .string();
}

std::string Fmu::resources_dir() const { return (fs::path(dir_) / "resources").string(); }

void Fmu::copy_into_resources(const std::string& file, const std::string& name) const {
  std::error_code ec;
  fs::copy_file(file, fs::path(resources_dir()) / name, fs::copy_options::overwrite_existing, ec);
  if (ec) {
    std::string msg = "FMU '";
    msg += path_;
    msg += "': cannot copy '";
    msg += file;
    msg += "' into its resources folder: ";
    msg += ec.message();
    throw FmuError(msg);
  }
}

void* Fmu::optional_symbol(const char* name) const {
  dlerror();
  return dlsym(lib_, name);
}

void* Fmu::symbol(const char* name) const {
  dlerror();
  void* s = dlsym(lib_, name);
  if (s == nullptr) {
    throw FmuError("FMU '" + path_ + "': the binary does not export " + std::string(name));
  }
  return s;
}

// ---------------------------------------------------------------- FmuInstance

struct FmuInstance::Api2 {
  fmi2InstantiateTYPE* instantiate;
  fmi2FreeInstanceTYPE* free_instance;
  fmi2SetDebugLoggingTYPE* set_debug_logging;
  fmi2SetupExperimentTYPE* setup_experiment;
  fmi2EnterInitializationModeTYPE* enter_init;
  fmi2ExitInitializationModeTYPE* exit_init;
  fmi2DoStepTYPE* do_step;
  fmi2TerminateTYPE* terminate;
  fmi2ResetTYPE* reset;
  fmi2GetRealTYPE* get_real;
  fmi2SetRealTYPE* set_real;
  fmi2GetIntegerTYPE* get_integer;
  fmi2SetIntegerTYPE* set_integer;
  fmi2GetBooleanTYPE* get_boolean;
  fmi2SetBooleanTYPE* set_boolean;
  fmi2GetStringTYPE* get_string;
  fmi2SetStringTYPE* set_string;
  fmi2GetFMUstateTYPE* get_state;
  fmi2SetFMUstateTYPE* set_state;
  fmi2FreeFMUstateTYPE* free_state;
  fmi2SerializedFMUstateSizeTYPE* state_size;
  fmi2SerializeFMUstateTYPE* serialize;
  fmi2DeSerializeFMUstateTYPE* deserialize;
};

struct FmuInstance::Api3 {
  fmi3InstantiateCoSimulationTYPE* instantiate;
  fmi3FreeInstanceTYPE* free_instance;
  fmi3SetDebugLoggingTYPE* set_debug_logging;
  fmi3EnterInitializationModeTYPE* enter_init;
  fmi3ExitInitializationModeTYPE* exit_init;
  fmi3DoStepTYPE* do_step;
  fmi3TerminateTYPE* terminate;
  fmi3ResetTYPE* reset;
  fmi3GetFloat64TYPE* get_float64;
  fmi3SetFloat64TYPE* set_float64;
  fmi3GetInt32TYPE* get_int32;
  fmi3SetInt32TYPE* set_int32;
  fmi3GetBooleanTYPE* get_boolean;
  fmi3SetBooleanTYPE* set_boolean;
  fmi3GetStringTYPE* get_string;
  fmi3SetStringTYPE* set_string;
  fmi3GetFMUStateTYPE* get_state;
  fmi3SetFMUStateTYPE* set_state;
  fmi3FreeFMUStateTYPE* free_state;
  fmi3SerializedFMUStateSizeTYPE* state_size;
  fmi3SerializeFMUStateTYPE* serialize;
  fmi3DeserializeFMUStateTYPE* deserialize;
};

namespace {

template <class T>
T* sym(const Fmu& fmu, const char* name) {
  return reinterpret_cast<T*>(fmu.symbol(name));
}

// An FMU-state function: required when the FMU declares canGetAndSetFMUState, else nullptr
// when the binary leaves it out (FmuInstance::get_state and the others then return Error).
template <class T>
T* state_sym(const Fmu& fmu, const char* name) {
  if (fmu.description().can_get_and_set_state) return sym<T>(fmu, name);
  return reinterpret_cast<T*>(fmu.optional_symbol(name));
}

extern "C" void footfall_importer_log2(fmi2ComponentEnvironment env, fmi2String /*instance*/,
                                       fmi2Status status, fmi2String category,
                                       fmi2String message, ...) {
  if (env == nullptr || message == nullptr) return;
  char buf[4096];
  va_list ap;
  va_start(ap, message);
  std::vsnprintf(buf, sizeof buf, message, ap);
  va_end(ap);
  static_cast<FmuInstance*>(env)->on_log(static_cast<int>(status), category ? category : "", buf);
}

extern "C" void footfall_importer_log3(fmi3InstanceEnvironment env, fmi3Status status,
                                       fmi3String category, fmi3String message) {
  if (env == nullptr || message == nullptr) return;
  static_cast<FmuInstance*>(env)->on_log(static_cast<int>(status), category ? category : "",
                                         message);
}

const char* status_name(int s) {
  switch (s) {
    case 0: return "OK";
    case 1: return "Warning";
    case 2: return "Discard";
    case 3: return "Error";
    case 4: return "Fatal";
    case 5: return "Pending";
    default: return "?";
  }
}

}  // namespace

FmuInstance::FmuInstance(std::shared_ptr<const Fmu> fmu, const std::string& instance_name,
                         LogHandler log, bool logging_on)
    : fmu_(std::move(fmu)), version_(fmu_->fmi_version()), name_(instance_name), log_(std::move(log)) {
  const Fmu& f = *fmu_;
  const std::string resources = f.resources_dir();
  if (version_ == 2) {
    api2_ = std::make_unique<Api2>(Api2{
        sym<fmi2InstantiateTYPE>(f, "fmi2Instantiate"),
        sym<fmi2FreeInstanceTYPE>(f, "fmi2FreeInstance"),
        sym<fmi2SetDebugLoggingTYPE>(f, "fmi2SetDebugLogging"),
        sym<fmi2SetupExperimentTYPE>(f, "fmi2SetupExperiment"),
        sym<fmi2EnterInitializationModeTYPE>(f, "fmi2EnterInitializationMode"),
        sym<fmi2ExitInitializationModeTYPE>(f, "fmi2ExitInitializationMode"),
        sym<fmi2DoStepTYPE>(f, "fmi2DoStep"),
        sym<fmi2TerminateTYPE>(f, "fmi2Terminate"),
        sym<fmi2ResetTYPE>(f, "fmi2Reset"),
        sym<fmi2GetRealTYPE>(f, "fmi2GetReal"),
        sym<fmi2SetRealTYPE>(f, "fmi2SetReal"),
        sym<fmi2GetIntegerTYPE>(f, "fmi2GetInteger"),
        sym<fmi2SetIntegerTYPE>(f, "fmi2SetInteger"),
        sym<fmi2GetBooleanTYPE>(f, "fmi2GetBoolean"),
        sym<fmi2SetBooleanTYPE>(f, "fmi2SetBoolean"),
        sym<fmi2GetStringTYPE>(f, "fmi2GetString"),
        sym<fmi2SetStringTYPE>(f, "fmi2SetString"),
        state_sym<fmi2GetFMUstateTYPE>(f, "fmi2GetFMUstate"),
        state_sym<fmi2SetFMUstateTYPE>(f, "fmi2SetFMUstate"),
        state_sym<fmi2FreeFMUstateTYPE>(f, "fmi2FreeFMUstate"),
        state_sym<fmi2SerializedFMUstateSizeTYPE>(f, "fmi2SerializedFMUstateSize"),
        state_sym<fmi2SerializeFMUstateTYPE>(f, "fmi2SerializeFMUstate"),
        state_sym<fmi2DeSerializeFMUstateTYPE>(f, "fmi2DeSerializeFMUstate"),
    });
    callbacks_.resize(sizeof(fmi2CallbackFunctions));
    auto* cb = reinterpret_cast<fmi2CallbackFunctions*>(callbacks_.data());
    *cb = fmi2CallbackFunctions{
        &footfall_importer_log2,
        [](std::size_t n, std::size_t size) -> void* { return std::calloc(n, size); },
        [](void* p) { std::free(p); }, nullptr, this};
    handle_ = api2_->instantiate(name_.c_str(), fmi2CoSimulation, f.description().token.c_str(),
                                 file_uri(resources).c_str(), cb, fmi2False,
                                 logging_on ? fmi2True : fmi2False);
  } else {
    api3_ = std::make_unique<Api3>(Api3{
        sym<fmi3InstantiateCoSimulationTYPE>(f, "fmi3InstantiateCoSimulation"),
        sym<fmi3FreeInstanceTYPE>(f, "fmi3FreeInstance"),
        sym<fmi3SetDebugLoggingTYPE>(f, "fmi3SetDebugLogging"),
        sym<fmi3EnterInitializationModeTYPE>(f, "fmi3EnterInitializationMode"),
        sym<fmi3ExitInitializationModeTYPE>(f, "fmi3ExitInitializationMode"),
        sym<fmi3DoStepTYPE>(f, "fmi3DoStep"),
        sym<fmi3TerminateTYPE>(f, "fmi3Terminate"),
        sym<fmi3ResetTYPE>(f, "fmi3Reset"),
        sym<fmi3GetFloat64TYPE>(f, "fmi3GetFloat64"),
        sym<fmi3SetFloat64TYPE>(f, "fmi3SetFloat64"),
        sym<fmi3GetInt32TYPE>(f, "fmi3GetInt32"),
        sym<fmi3SetInt32TYPE>(f, "fmi3SetInt32"),
        sym<fmi3GetBooleanTYPE>(f, "fmi3GetBoolean"),
        sym<fmi3SetBooleanTYPE>(f, "fmi3SetBoolean"),
        sym<fmi3GetStringTYPE>(f, "fmi3GetString"),
        sym<fmi3SetStringTYPE>(f, "fmi3SetString"),
        state_sym<fmi3GetFMUStateTYPE>(f, "fmi3GetFMUState"),
        state_sym<fmi3SetFMUStateTYPE>(f, "fmi3SetFMUState"),
        state_sym<fmi3FreeFMUStateTYPE>(f, "fmi3FreeFMUState"),
        state_sym<fmi3SerializedFMUStateSizeTYPE>(f, "fmi3SerializedFMUStateSize"),
        state_sym<fmi3SerializeFMUStateTYPE>(f, "fmi3SerializeFMUState"),
        state_sym<fmi3DeserializeFMUStateTYPE>(f, "fmi3DeserializeFMUState"),
    });
    // FMI 3: loggingOn = false forbids every log call, errors included, and this importer
    // reports an FMU's errors with its messages; so for an FMU that declares log categories it
    // instantiates with logging on and, unless asked for logging, turns off the declared
    // categories that are not logStatus* ones (an FMU that declares none keeps loggingOn as
    // asked: there is no category to keep).
    const bool quiet = !logging_on && !f.description().log_categories.empty();
    const std::string res = resources + "/";
    handle_ = api3_->instantiate(name_.c_str(), f.description().token.c_str(), res.c_str(), false,
                                 logging_on || quiet, false, false, nullptr, 0, this,
                                 &footfall_importer_log3, nullptr);
    if (handle_ != nullptr && quiet && quiet_debug_categories() >= kFmiError) {
      free_instance();
      throw FmuError("FMU '" + f.path() + "': fmi3SetDebugLogging of '" + name_ + "' failed" +
                     (last_error_.empty() ? std::string() : ": " + last_error_));
    }
  }
  if (handle_ == nullptr) {
    throw FmuError("FMU '" + f.path() + "': instantiation of '" + name_ + "' failed" +
                   (last_error_.empty() ? std::string() : ": " + last_error_));
  }
}

int FmuInstance::quiet_debug_categories() {
  std::vector<std::string> debug;
  for (const std::string& c : fmu_->description().log_categories)
    if (c.rfind("logStatus", 0) != 0) debug.push_back(c);
  return debug.empty() ? kFmiOk : set_debug_logging(false, debug);
}

FmuInstance::~FmuInstance() {
  if (!freed_) free_instance();
}

void FmuInstance::free_instance() {
  freed_ = true;
  if (version_ == 2) api2_->free_instance(handle_);
  else api3_->free_instance(handle_);
}

void FmuInstance::on_log(int status, const char* category, const std::string& message) {
  if (status >= kFmiError) last_error_ = message;
  if (log_) log_(LogRecord{status, category, message});
}

void FmuInstance::check(int status, std::string_view what) const {
  if (status == kFmiOk || status == kFmiWarning) return;
  throw FmuError("FMU '" + fmu_->path() + "' instance '" + name_ + "': " + std::string(what) +
                 " returned " + status_name(status) +
                 (last_error_.empty() ? std::string() : ": " + last_error_));
}

int FmuInstance::set_debug_logging(bool on, const std::vector<std::string>& categories) {
  std::vector<const char*> c;
  c.reserve(categories.size());
  for (const auto& s : categories) c.push_back(s.c_str());
  if (version_ == 2)
    return api2_->set_debug_logging(handle_, on ? fmi2True : fmi2False, c.size(), c.data());
  return api3_->set_debug_logging(handle_, on, c.size(), c.data());
}

int FmuInstance::enter_initialization(double start_time) {
  if (version_ == 2) {
    const int st = api2_->setup_experiment(handle_, fmi2False, 0.0, start_time, fmi2False, 0.0);
    if (st >= kFmiError) return st;
    return api2_->enter_init(handle_);
  }
  return api3_->enter_init(handle_, false, 0.0, start_time, false, 0.0);
}

int FmuInstance::exit_initialization() {
  if (version_ == 2) return api2_->exit_init(handle_);
  return api3_->exit_init(handle_);
}

int FmuInstance::do_step(double t, double h) {
  if (version_ == 2) return api2_->do_step(handle_, t, h, fmi2True);
  bool event = false, term = false, early = false;
  double last = 0.0;
  return api3_->do_step(handle_, t, h, true, &event, &term, &early, &last);
}

int FmuInstance::terminate() {
  if (version_ == 2) return api2_->terminate(handle_);
  return api3_->terminate(handle_);
}
int FmuInstance::reset() { if (version_ == 2) return api2_->reset(handle_);
  return api3_->reset(handle_); }

int FmuInstance::get_float64(const std::uint32_t* vrs, std::size_t nvr, double* v, std::size_t n) {
  if (version_ == 2) return api2_->get_real(handle_, vrs, nvr, v);
  return api3_->get_float64(handle_, vrs, nvr, v, n);
}
int FmuInstance::set_float64(const std::uint32_t* vrs, std::size_t nvr, const double* v,
                             std::size_t n) {
  if (version_ == 2) return api2_->set_real(handle_, vrs, nvr, v);
  return api3_->set_float64(handle_, vrs, nvr, v, n);
}
int FmuInstance::get_int32(const std::uint32_t* vrs, std::size_t nvr, std::int32_t* v,
                           std::size_t n) {
  if (version_ == 2) return api2_->get_integer(handle_, vrs, nvr, v);
  return api3_->get_int32(handle_, vrs, nvr, v, n);
}
int FmuInstance::set_int32(const std::uint32_t* vrs, std::size_t nvr, const std::int32_t* v,
                           std::size_t n) {
  if (version_ == 2) return api2_->set_integer(handle_, vrs, nvr, v);
  return api3_->set_int32(handle_, vrs, nvr, v, n);
}
int FmuInstance::get_bool(const std::uint32_t* vrs, std::size_t nvr, bool* v, std::size_t n) {
  if (version_ == 3) return api3_->get_boolean(handle_, vrs, nvr, v, n);
  bool_scratch_.resize(nvr);
  const int st = api2_->get_boolean(handle_, vrs, nvr, bool_scratch_.data());
  if (st < kFmiError && v != nullptr) {
    for (std::size_t i = 0; i < nvr; ++i) v[i] = bool_scratch_[i] != 0;
  }
  return st;
}
int FmuInstance::set_bool(const std::uint32_t* vrs, std::size_t nvr, const bool* v, std::size_t n) {
  if (version_ == 3) return api3_->set_boolean(handle_, vrs, nvr, v, n);
  bool_scratch_.resize(nvr);
  for (std::size_t i = 0; i < nvr && v != nullptr; ++i) bool_scratch_[i] = v[i] ? fmi2True : fmi2False;
  return api2_->set_boolean(handle_, vrs, nvr, v != nullptr ? bool_scratch_.data() : nullptr);
}
int FmuInstance::get_string(const std::uint32_t* vrs, std::size_t nvr, const char** v,
                            std::size_t n) {
  if (version_ == 2) return api2_->get_string(handle_, vrs, nvr, v);
  return api3_->get_string(handle_, vrs, nvr, v, n);
}
int FmuInstance::set_string(const std::uint32_t* vrs, std::size_t nvr, const char* const* v,
                            std::size_t n) {
  if (version_ == 2) return api2_->set_string(handle_, vrs, nvr, v);
  return api3_->set_string(handle_, vrs, nvr, v, n);
}

int FmuInstance::missing_state_function(const char* name) {
  last_error_ = std::string("the binary does not export ") + (version_ == 2 ? "fmi2" : "fmi3") +
                name + " (the FMU declares no FMU-state support)";
  return kFmiError;
}

bool FmuInstance::has_state_functions() const {
  if (version_ == 2)
    return api2_->get_state && api2_->set_state && api2_->free_state && api2_->state_size &&
           api2_->serialize && api2_->deserialize;
  return api3_->get_state && api3_->set_state && api3_->free_state && api3_->state_size &&
         api3_->serialize && api3_->deserialize;
}

int FmuInstance::get_state(void** s) {
  if (!has_state_functions())
    return missing_state_function(version_ == 2 ? "GetFMUstate" : "GetFMUState");
  if (version_ == 2) return api2_->get_state(handle_, s);
  return api3_->get_state(handle_, s);
}
int FmuInstance::set_state(void* s) {
  if (!has_state_functions())
    return missing_state_function(version_ == 2 ? "SetFMUstate" : "SetFMUState");
  if (version_ == 2) return api2_->set_state(handle_, s);
  return api3_->set_state(handle_, s);
}
int FmuInstance::free_state(void** s) {
  if (!has_state_functions())
    return missing_state_function(version_ == 2 ? "FreeFMUstate" : "FreeFMUState");
  if (version_ == 2) return api2_->free_state(handle_, s);
  return api3_->free_state(handle_, s);
}
int FmuInstance::serialize_state(void* s, std::vector<std::uint8_t>& bytes) {
  if (!has_state_functions())
    return missing_state_function(version_ == 2 ? "SerializeFMUstate" : "SerializeFMUState");
  std::size_t size = 0;
  const int st = version_ == 2 ? static_cast<int>(api2_->state_size(handle_, s, &size))
                               : static_cast<int>(api3_->state_size(handle_, s, &size));
  if (st >= kFmiError) return st;
  bytes.resize(size);
  if (version_ == 2) return api2_->serialize(handle_, s, reinterpret_cast<fmi2Byte*>(bytes.data()), size);
  return api3_->serialize(handle_, s, bytes.data(), size);
}
int FmuInstance::deserialize_state(const std::vector<std::uint8_t>& bytes, void** s) {
  if (!has_state_functions())
    return missing_state_function(version_ == 2 ? "DeSerializeFMUstate" : "DeserializeFMUState");
  if (version_ == 2) return api2_->deserialize(handle_, reinterpret_cast<const fmi2Byte*>(bytes.data()),
                                            bytes.size(), s);
  return api3_->deserialize(handle_, bytes.data(), bytes.size(), s);
}

std::vector<std::uint8_t> FmuInstance::saved_state() {
  std::vector<std::uint8_t> bytes;
  void* state = nullptr;
  check(get_state(&state), "GetFMUState");
  const int st = serialize_state(state, bytes);
  free_state(&state);
  check(st, "SerializeFMUState");
  return bytes;
}

void FmuInstance::restore_saved_state(const std::vector<std::uint8_t>& bytes) {
  void* state = nullptr;
  check(deserialize_state(bytes, &state), "DeserializeFMUState");
  const int st = set_state(state);
  free_state(&state);
  check(st, "SetFMUState");
}

}  // namespace footfall::fmu
