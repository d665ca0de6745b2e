// footfall's own FMU importer: unzips an .fmu (libzip) into a private temporary folder,
// reads modelDescription.xml (fmiVersion 2.0 or 3.0, variables name -> value reference),
// dlopens the binary where the standard puts it for 64-bit Linux (FMI 2.0:
// binaries/linux64/<modelIdentifier>.so; FMI 3.0: binaries/x86_64-linux/...) and drives one or more co-simulation
// instances through a version-independent C++ wrapper. Errors are FmuError exceptions whose
// message names the FMU, the call and, where there is one, the variable; the FMU's own log
// messages reach a LogHandler (and the last error message is quoted in the exception).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace footfall::fmu {

class FmuError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ---- a minimal XML reader (elements and attributes; enough for modelDescription.xml) ----
struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<XmlElement> children;
  const std::string* attribute(std::string_view key) const;
  const XmlElement* child(std::string_view child_name) const;
};
// Throws FmuError("XML: <what> at line N") on malformed input.
XmlElement parse_xml(std::string_view text);

// The folder under binaries/ of a 64-bit Linux binary, as the standard names it: "linux64"
// (FMI 2.0.x section 2.3), "x86_64-linux" (FMI 3.0, platform tuple).
std::string_view platform_folder(int fmi_version);

// ---- modelDescription.xml ----
struct ModelVariable {
  std::string name;
  std::uint32_t vr = 0;
  std::string type;         // element name: Real/Integer/Boolean/String (2), Float64/... (3)
  std::string causality;    // as written, "local" if absent
  std::string variability;  // as written, "" if absent
  std::string initial;
  std::string unit;
  std::string start;        // attribute (or <Start value> for FMI 3 strings); "" if none
  bool has_start = false;
  std::vector<std::size_t> dims;  // FMI 3 <Dimension start>; empty for scalars
  std::size_t elements() const;
};

struct ModelDescription {
  int fmi_version = 0;  // 2 or 3
  std::string model_name;
  std::string model_identifier;  // of the CoSimulation element
  std::string token;             // guid (2) / instantiationToken (3)
  double default_step = 0.0;     // DefaultExperiment stepSize, 0 if absent
  bool can_get_and_set_state = false;
  bool can_serialize_state = false;
  bool can_handle_variable_step = false;
  std::vector<std::string> log_categories;
  std::vector<ModelVariable> variables;
  std::vector<std::uint32_t> output_vrs;  // ModelStructure outputs (FMI 2: by index)

  // Throws FmuError naming the variable if there is none of that name.
  const ModelVariable& variable(std::string_view name) const;
  const ModelVariable* find(std::string_view name) const;
};
ModelDescription parse_model_description(std::string_view xml);

// ---- an unpacked, loaded FMU ----
class Fmu {
 public:
  // Unzips fmu_path into a fresh temporary folder and loads the co-simulation binary.
  explicit Fmu(const std::string& fmu_path);
  ~Fmu();
  Fmu(const Fmu&) = delete;
  Fmu& operator=(const Fmu&) = delete;

  const ModelDescription& description() const { return md_; }
  int fmi_version() const { return md_.fmi_version; }
  const std::string& path() const { return path_; }
  const std::string& unpacked_dir() const { return dir_; }
  std::string binary_path() const;
  std::string resources_dir() const;  // absolute, no trailing slash
  // Copies `file` into resources_dir() as `name` (a plain file name; an earlier copy is
  // replaced), for a file parameter the FMU resolves relative to its resources (a robot's
  // URDF). Throws FmuError naming the FMU, the file and the reason.
  void copy_into_resources(const std::string& file, const std::string& name) const;
  // dlsym; throws FmuError naming the symbol if missing.
  void* symbol(const char* name) const;
  // dlsym; nullptr if missing.
  void* optional_symbol(const char* name) const;

 private:
  std::string path_;
  std::string dir_;
  ModelDescription md_;
  void* lib_ = nullptr;
};

struct LogRecord {
  int status = 0;  // fmi2Status / fmi3Status value (0 OK .. 4 Fatal)
  std::string category;
  std::string message;
};
using LogHandler = std::function<void(const LogRecord&)>;

// Status values common to both versions.
enum FmiStatus : int { kFmiOk = 0, kFmiWarning = 1, kFmiDiscard = 2, kFmiError = 3, kFmiFatal = 4 };

// One co-simulation instance of a loaded FMU. The raw calls return the FMI status (never
// throw); the checked_* helpers throw FmuError on Error/Fatal (and on Discard), quoting the
// FMU's last error message. Not copyable; several instances of one Fmu are independent.
class FmuInstance {
 public:
  FmuInstance(std::shared_ptr<const Fmu> fmu, const std::string& instance_name,
              LogHandler log = {}, bool logging_on = false);
  ~FmuInstance();  // frees the instance (and its FMU states)
  FmuInstance(const FmuInstance&) = delete;
  FmuInstance& operator=(const FmuInstance&) = delete;

  int fmi_version() const { return version_; }
  const Fmu& fmu() const { return *fmu_; }
  void* handle() const { return handle_; }  // fmi2Component / fmi3Instance
  const std::string& last_error() const { return last_error_; }

  // Value reference by exact name (FMI 2 scalar name "q_joint[3]", FMI 3 array name).
  std::uint32_t vr(std::string_view name) const { return fmu_->description().variable(name).vr; }

  int set_debug_logging(bool on, const std::vector<std::string>& categories = {});
  // FMI 2: fmi2SetupExperiment + fmi2EnterInitializationMode; FMI 3:
  // fmi3EnterInitializationMode.
  int enter_initialization(double start_time);
  int exit_initialization();
  int do_step(double t, double h);
  int terminate();
  int reset();
  // Frees the instance now (the destructor then does nothing). Calling free_instance twice
  // calls the FMU's free function twice (for the double-free test).
  void free_instance();

  // FMI 2: one value per vr; FMI 3: n_values = the elements addressed by the vrs.
  int get_float64(const std::uint32_t* vrs, std::size_t nvr, double* values, std::size_t n);
  int set_float64(const std::uint32_t* vrs, std::size_t nvr, const double* values, std::size_t n);
  int get_int32(const std::uint32_t* vrs, std::size_t nvr, std::int32_t* values, std::size_t n);
  int set_int32(const std::uint32_t* vrs, std::size_t nvr, const std::int32_t* values,
                std::size_t n);
  int get_bool(const std::uint32_t* vrs, std::size_t nvr, bool* values, std::size_t n);
  int set_bool(const std::uint32_t* vrs, std::size_t nvr, const bool* values, std::size_t n);
  int get_string(const std::uint32_t* vrs, std::size_t nvr, const char** values, std::size_t n);
  int set_string(const std::uint32_t* vrs, std::size_t nvr, const char* const* values,
                 std::size_t n);

  // FMU state. The standards require every FMU to export these six functions, but exporters
  // in use leave them out when canGetAndSetFMUState is false (FMPy refuses such FMUs), and an
  // estimator in footfall's loop does not need them: such an FMU loads, and these calls
  // return Error (the message names the missing function). An FMU that declares the
  // capability and lacks a function is refused when it is instantiated.
  int get_state(void** state);
  int set_state(void* state);
  int free_state(void** state);
  int serialize_state(void* state, std::vector<std::uint8_t>& bytes);
  int deserialize_state(const std::vector<std::uint8_t>& bytes, void** state);
  // The two a save and a restore make: get + serialize (+ free), deserialize + set (+ free);
  // FmuError (check()) naming the call that failed.
  std::vector<std::uint8_t> saved_state();
  void restore_saved_state(const std::vector<std::uint8_t>& bytes);

  // Throws FmuError("<fmu>: <what> returned <status>: <last error message>") unless
  // status is OK or Warning.
  void check(int status, std::string_view what) const;

  // Called by the FMU's logger callback (internal).
  void on_log(int status, const char* category, const std::string& message);

 private:
  struct Api2;
  struct Api3;
  bool has_state_functions() const;
  // FMI 3, logging not asked for: the declared categories other than logStatus* off.
  int quiet_debug_categories();
  // Sets last_error() to name the function and returns Error.
  int missing_state_function(const char* name);

  std::shared_ptr<const Fmu> fmu_;
  int version_;
  std::string name_;
  LogHandler log_;
  std::unique_ptr<Api2> api2_;
  std::unique_ptr<Api3> api3_;
  void* handle_ = nullptr;
  bool freed_ = false;
  std::string last_error_;
  std::vector<int> bool_scratch_;
  std::vector<char> callbacks_;  // fmi2CallbackFunctions storage (kept alive)
};

}  // namespace footfall::fmu
