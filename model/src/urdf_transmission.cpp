// The URDF's <transmission> extension (robot_description.hpp): gear ratio, footfall:rotor,
// footfall:motor and footfall:encoder per joint, read with TinyXML (urdfdom ignores
// transmissions).
#include <algorithm>
#include <cmath>
#include <locale>
#include <sstream>
#include <string>
#include <tinyxml.h>

#include "urdf_detail.hpp"

namespace footfall::model::urdf_detail {
namespace {

constexpr const char* kRotorTag = "footfall:rotor";
constexpr const char* kMotorTag = "footfall:motor";
constexpr const char* kEncoderTag = "footfall:encoder";
constexpr long long kMaxEncoderCounts = 1LL << 30;  // the scenario key's bound too

// A strict number: the whole text, finite.
double parse_number(const std::string& file, const std::string& what, const char* text) {
  if (!text) fail(file, what + ": missing number");
  const std::string s(text);
  std::istringstream is(s);
  is.imbue(std::locale::classic());
  double v = 0;
  is >> v;
  std::string rest;
  if (is.fail() || (is >> rest) || !std::isfinite(v))
    fail(file, what + ": '" + s + "' is not a finite number");
  return v;
}

Eigen::Vector3d parse_vec3(const std::string& file, const std::string& what, const char* text,
                           const Eigen::Vector3d& fallback) {
  if (!text) return fallback;
  const std::string s(text);
  std::istringstream is(s);
  is.imbue(std::locale::classic());
  Eigen::Vector3d v;
  std::string rest;
  if (!(is >> v.x() >> v.y() >> v.z()) || (is >> rest) || !v.allFinite())
    fail(file, what + ": '" + s + "' is not three finite numbers");
  return v;
}

const TiXmlElement* only_child(const std::string& file, const std::string& what,
                               const TiXmlElement& parent, const char* tag, bool required) {
  const TiXmlElement* first = parent.FirstChildElement(tag);
  if (!first) {
    if (required) fail(file, what + ": missing <" + tag + ">");
    return nullptr;
  }
  if (first->NextSiblingElement(tag)) fail(file, what + ": more than one <" + tag + ">");
  return first;
}

// <origin xyz rpy>: URDF's convention, R = Rz(yaw) Ry(pitch) Rx(roll); absent = identity.
Eigen::Isometry3d parse_origin(const std::string& file, const std::string& what,
                               const TiXmlElement& parent) {
  const TiXmlElement* o = only_child(file, what, parent, "origin", false);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (!o) return X;
  const Eigen::Vector3d xyz =
      parse_vec3(file, what + " <origin xyz>", o->Attribute("xyz"), Eigen::Vector3d::Zero());
  const Eigen::Vector3d rpy =
      parse_vec3(file, what + " <origin rpy>", o->Attribute("rpy"), Eigen::Vector3d::Zero());
  if (xyz.cwiseAbs().maxCoeff() > kMaxLength)
    fail(file, what + " <origin xyz> must be within +-" + num(kMaxLength) + " m");
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = xyz;
  return X;
}

double positive_attribute(const std::string& file, const std::string& what,
                          const TiXmlElement& e, const char* name, double max) {
  const char* text = e.Attribute(name);
  if (!text) fail(file, what + ": missing attribute " + name);
  const double v = parse_number(file, what + " " + name, text);
  if (!(v > 0 && v <= max))
    fail(file, what + " " + name + " = " + num(v) + " must be in (0, " + num(max) + "]");
  return v;
}

RotorDesc parse_rotor(const std::string& file, const std::string& what, const TiXmlElement& e,
                      const Eigen::Isometry3d& X_PL) {
  RotorDesc r;
  r.X_PR = X_PL * parse_origin(file, what, e);
  const TiXmlElement* axis = only_child(file, what, e, "axis", true);
  const Eigen::Vector3d a =
      parse_vec3(file, what + " <axis xyz>", axis->Attribute("xyz"), Eigen::Vector3d::Zero());
  if (!(a.norm() > 1e-9)) fail(file, what + " <axis xyz> must be a nonzero vector");
  r.axis_R = a.normalized();
  const TiXmlElement* in = only_child(file, what, e, "inertial", true);
  const std::string iw = what + " <inertial>";
  const Eigen::Isometry3d X_RC = parse_origin(file, iw, *in);
  const TiXmlElement* mass = only_child(file, iw, *in, "mass", true);
  r.mass = positive_attribute(file, iw + " <mass>", *mass, "value", kMaxMass);
  const TiXmlElement* inertia = only_child(file, iw, *in, "inertia", true);
  auto entry = [&](const char* name) {
    return parse_number(file, iw + " <inertia " + name + ">", inertia->Attribute(name));
  };
  Eigen::Matrix3d I_C;
  I_C << entry("ixx"), entry("ixy"), entry("ixz"),  //
      entry("ixy"), entry("iyy"), entry("iyz"),     //
      entry("ixz"), entry("iyz"), entry("izz");
  check_inertia_of(file, what, I_C);
  r.p_RCom = X_RC.translation();
  r.I_Rcom = X_RC.linear() * I_C * X_RC.linear().transpose();
  return r;
}

MotorDesc parse_motor(const std::string& file, const std::string& what, const TiXmlElement& e) {
  MotorDesc m;
  m.torque_constant = positive_attribute(file, what, e, "torque_constant", 1e6);
  m.resistance = positive_attribute(file, what, e, "resistance", 1e6);
  m.max_torque = positive_attribute(file, what, e, "max_torque", 1e6);
  m.max_voltage = positive_attribute(file, what, e, "max_voltage", 1e6);
  return m;
}

// <footfall:encoder counts_per_motor_rev="N">: a whole number in [1, 2^30].
int parse_encoder(const std::string& file, const std::string& what, const TiXmlElement& e) {
  const char* text = e.Attribute("counts_per_motor_rev");
  if (!text) fail(file, what + ": missing attribute counts_per_motor_rev");
  const std::string s(text);
  std::size_t used = 0;
  long long n = 0;
  if (!s.empty() && std::isdigit(static_cast<unsigned char>(s[0]))) {  // no sign, no blanks
    try {
      n = std::stoll(s, &used);
    } catch (const std::out_of_range&) {
      used = 0;
    }
  }
  if (used == 0 || used != s.size() || n < 1 || n > kMaxEncoderCounts)
    fail(file, what + " counts_per_motor_rev = '" + s + "' must be a whole number in [1, " +
                   std::to_string(kMaxEncoderCounts) + "]");
  return static_cast<int>(n);
}

// Every transmission that states an encoder states the same counts (one sensor resolution).
void check_encoders_agree(const std::string& file, const RobotDescription& robot) {
  const BodyDesc* first = nullptr;
  for (const BodyDesc& b : robot.bodies) {
    if (!b.transmission || b.transmission->encoder_counts == 0) continue;
    if (!first) {
      first = &b;
    } else if (b.transmission->encoder_counts != first->transmission->encoder_counts) {
      fail(file, cat("transmission '", b.transmission->name, "' <", kEncoderTag,
                     "> counts_per_motor_rev = ", std::to_string(b.transmission->encoder_counts),
                     " differs from ", std::to_string(first->transmission->encoder_counts),
                     " of joint '", first->joint, "' (joint '", b.joint,
                     "'): the sensors have one resolution for every joint"));
    }
  }
}

// The type attribute of the URDF's <joint name="..."> ("" when there is none).
std::string urdf_joint_type(const TiXmlElement& robot, const std::string& name) {
  for (const TiXmlElement* j = robot.FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* n = j->Attribute("name");
    const char* type = j->Attribute("type");
    if (n && name == n) return type ? type : "";
  }
  return "";
}

}  // namespace

void read_transmissions(const std::string& file, const std::string& text,
                        const std::map<std::string, int>& merged_into,
                        const std::map<std::string, Eigen::Isometry3d>& link_in_body,
                        RobotDescription& robot) {
  if (text.find("<transmission") == std::string::npos) return;  // nothing to read
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) fail(file, std::string("malformed XML: ") + doc.ErrorDesc());
  const TiXmlElement* root = doc.RootElement();
  if (!root) return;
  for (const TiXmlElement* t = root->FirstChildElement("transmission"); t;
       t = t->NextSiblingElement("transmission")) {
    const char* name = t->Attribute("name");
    const std::string tname = name ? name : "";
    const std::string what = "transmission '" + tname + "'";
    if (tname.empty()) fail(file, "a <transmission> has no name");
    const TiXmlElement* joint = only_child(file, what, *t, "joint", true);
    const char* jn = joint->Attribute("name");
    if (!jn) fail(file, what + ": <joint> has no name");
    const std::string jname(jn);
    auto body = std::find_if(robot.bodies.begin(), robot.bodies.end(), [&](const BodyDesc& b) {
      return b.joint == jname && b.type == JointType::kRevolute;
    });
    if (body == robot.bodies.end() && urdf_joint_type(*root, jname) == "fixed") {
      // A ROS transmission on a fixed joint (e.g. a gripper's locked fingers) drives nothing.
      robot.warnings.push_back(cat(what, " on the fixed joint '", jname, "' ignored"));
      continue;
    }
    if (body == robot.bodies.end())
      fail(file, cat(what, ": joint '", jname, "' is not a revolute or continuous joint of the robot"));
    if (body->transmission)
      fail(file, cat(what, ": joint '", jname, "' already has transmission '",
                     body->transmission->name, "'"));
    const TiXmlElement* actuator = only_child(file, what, *t, "actuator", true);
    TransmissionDesc td;
    td.name = tname;
    const TiXmlElement* red = only_child(file, what + " <actuator>", *actuator,
                                         "mechanicalReduction", true);
    td.gear_ratio = parse_number(file, what + " <mechanicalReduction>", red->GetText());
    if (!(td.gear_ratio > 0 && td.gear_ratio <= kMaxGearRatio))
      fail(file, what + " <mechanicalReduction> = " + num(td.gear_ratio) + " must be in (0, " +
                     num(kMaxGearRatio) + "]");
    for (const TiXmlElement* c = actuator->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->ValueStr();
      if (tag.rfind("footfall:", 0) == 0 && tag != kRotorTag && tag != kMotorTag &&
          tag != kEncoderTag)
        fail(file, cat(what, ": unknown element <", tag, "> (expected <", kRotorTag, ">, <",
                       kMotorTag, "> or <", kEncoderTag, ">)"));
    }
    if (const TiXmlElement* r = only_child(file, what, *actuator, kRotorTag, false)) {
      const std::string rw = what + " <" + kRotorTag + ">";
      const char* ln = r->Attribute("link");
      if (!ln) fail(file, rw + ": missing attribute link (the carrier link)");
      const auto carrier = merged_into.find(ln);
      if (carrier == merged_into.end()) fail(file, rw + ": link '" + ln + "' not found");
      if (carrier->second != body->parent)
        fail(file, cat(rw, ": link '", ln, "' must be the parent link of joint '", jname,
                       "' (or a link fixed to it): the rotor is carried by the joint's parent"));
      td.rotor = parse_rotor(file, rw, *r, link_in_body.at(ln));
    }
    if (const TiXmlElement* m = only_child(file, what, *actuator, kMotorTag, false))
      td.motor = parse_motor(file, what + " <" + kMotorTag + ">", *m);
    if (const TiXmlElement* e = only_child(file, what, *actuator, kEncoderTag, false))
      td.encoder_counts =
          parse_encoder(file, cat(what, " (joint '", jname, "') <", kEncoderTag, ">"), *e);
    body->transmission = std::move(td);
  }
  check_encoders_agree(file, robot);
}

}  // namespace footfall::model::urdf_detail
