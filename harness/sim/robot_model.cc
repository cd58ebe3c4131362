#include "harness/sim/robot_model.h"

#include <console_bridge/console.h>

#include <urdf_parser/urdf_parser.h>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <mutex>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "harness/core/json_reader.h"

namespace solobench::sim {
namespace {

// urdfdom reports parse problems through console_bridge and returns nullptr; this handler
// collects those messages so the exception can carry them instead of stderr.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) lines.push_back(text);
  }
  std::vector<std::string> lines;
};

// urdfdom reads "nan", "inf" and "1e999" as 0 or infinity without a word, so numbers are
// checked in the text first: every token of a numeric attribute must be a finite number.
void CheckNumbers(const std::string& text, const std::filesystem::path& path) {
  static const std::regex attribute(
      R"re(\b(value|ixx|ixy|ixz|iyy|iyz|izz|xyz|rpy|lower|upper|effort|velocity|damping|)re"
      R"re(friction|radius|length|size|scale)\s*=\s*(?:"([^"]*)"|'([^']*)'))re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), attribute);
       it != std::sregex_iterator(); ++it) {
    const std::string value = (*it)[2].matched ? (*it)[2].str() : (*it)[3].str();
    std::istringstream tokens(value);
    for (std::string token; tokens >> token;) {
      char* end = nullptr;
      const double x = std::strtod(token.c_str(), &end);
      if (*end == '\0' && std::isfinite(x)) continue;
      const auto line = 1 + std::count(text.begin(), text.begin() + it->position(), '\n');
      throw std::runtime_error(path.string() + ":" + std::to_string(line) + ": " + (*it)[1].str() +
                               "=\"" + value + "\": expected finite numbers, got " + token);
    }
  }
}

urdf::ModelInterfaceSharedPtr ParseUrdf(const std::filesystem::path& path) {
  std::string error;
  const std::string text = core::ReadText(path.string(), &error);
  if (!error.empty())
    throw std::runtime_error(path.string() + ": cannot read URDF file (" + error + ")");
  CheckNumbers(text, path);
  // console_bridge's handler is process-global: serialize loads.
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  CollectingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    handler.lines.push_back(e.what());
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    std::string msg = path.string() + ": invalid URDF";
    for (const auto& l : handler.lines) msg += "\n  " + l;
    throw std::runtime_error(msg);
  }
  return model;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

Primitive ToPrimitive(const urdf::Geometry& g, const urdf::Pose& origin, const std::string& where) {
  Primitive p;
  p.X_LS = ToIsometry(origin);
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      p.kind = Primitive::Kind::kBox;
      p.size = {b.dim.x, b.dim.y, b.dim.z};
      break;
    }
    case urdf::Geometry::SPHERE:
      p.kind = Primitive::Kind::kSphere;
      p.size = {static_cast<const urdf::Sphere&>(g).radius, 0, 0};
      break;
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      p.kind = Primitive::Kind::kCylinder;
      p.size = {c.radius, c.length, 0};
      break;
    }
    default:
      throw std::runtime_error(where + ": only box, sphere and cylinder geometry is supported");
  }
  return p;
}

// A number as a message shows it: "nan" and "inf" as such, not std::to_string's 0.000000.
std::string Num(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

// Inertia about the COM in the inertial frame I, rotated to its principal axes. Keeps the
// products of inertia: dropping them would misplace the leg's swing dynamics.
void SetInertia(const urdf::Inertial& in, LinkModel& link) {
  const Eigen::Isometry3d X_LI = ToIsometry(in.origin);
  Eigen::Matrix3d I_I;
  I_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I_I);
  Eigen::Matrix3d R_IB = eig.eigenvectors();
  if (R_IB.determinant() < 0) R_IB.col(2) = -R_IB.col(2);  // keep a right-handed frame
  link.mass_kg = in.mass;
  link.inertia_B = eig.eigenvalues();
  link.X_LB = X_LI;
  link.X_LB.linear() = X_LI.linear() * R_IB;
}

// The joint type, axis and limits of a link's parent joint.
void SetParentJoint(const urdf::Joint& j, const std::string& file, LinkModel& m) {
  const std::string jwhere = file + ": joint '" + j.name + "'";
  m.joint_name = j.name;
  m.X_PL_zero = ToIsometry(j.parent_to_joint_origin_transform);
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS: {
      m.joint_type = JointType::kRevolute;
      Eigen::Vector3d a(j.axis.x, j.axis.y, j.axis.z);
      if (a.norm() < 1e-9) throw std::runtime_error(jwhere + ": zero <axis>");
      m.axis_L = a.normalized();
      m.continuous = j.type == urdf::Joint::CONTINUOUS;
      const double inf = std::numeric_limits<double>::infinity();
      m.lower_rad = m.continuous || !j.limits ? -inf : j.limits->lower;
      m.upper_rad = m.continuous || !j.limits ? inf : j.limits->upper;
      if (!m.continuous && j.limits) {
        const urdf::JointLimits& l = *j.limits;
        if (!std::isfinite(l.lower) || !std::isfinite(l.upper) || !(l.lower <= l.upper))
          throw std::runtime_error(jwhere +
                                   ": <limit> must have finite lower <= upper, got lower " +
                                   Num(l.lower) + ", upper " + Num(l.upper) + " rad");
        if (!std::isfinite(l.effort) || l.effort < 0 || !std::isfinite(l.velocity) ||
            l.velocity < 0)
          throw std::runtime_error(
              jwhere + ": <limit> effort and velocity must be finite and >= " + "0, got effort " +
              Num(l.effort) + " N m, velocity " + Num(l.velocity) + " rad/s");
      }
      break;
    }
    case urdf::Joint::FIXED:
      m.joint_type = JointType::kFixed;
      break;
    default:
      throw std::runtime_error(jwhere +
                               ": unsupported joint type (allowed: revolute, "
                               "continuous, fixed)");
  }
}

// Why a link's inertial cannot be a rigid body's, or "": a finite mass > 0, a finite tensor,
// principal moments >= 0 that obey the triangle inequality (each at most the sum of the other
// two, as for any real mass distribution). Bullet would integrate anything, and "survive".
std::string InertialProblem(const urdf::Inertial& in, const Eigen::Vector3d& principal) {
  if (!std::isfinite(in.mass) || !(in.mass > 0))
    return "<mass value> must be a finite number > 0 kg, got " + Num(in.mass);
  for (double v : {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz})
    if (!std::isfinite(v)) return "<inertia> must be finite, got a value " + Num(v);
  const std::string moments = "principal moments " + Num(principal[0]) + ", " + Num(principal[1]) +
                              ", " + Num(principal[2]);
  if (principal.minCoeff() < 0)
    return "inertia tensor is not positive semi-definite (" + moments + " kg m^2)";
  const double tolerance = 1e-9 + 1e-6 * principal.sum();
  for (int k = 0; k < 3; ++k) {
    if (principal[k] > principal[(k + 1) % 3] + principal[(k + 2) % 3] + tolerance)
      return "inertia breaks the triangle inequality (each principal moment at most the sum of "
             "the other two; " +
             moments + " kg m^2)";
  }
  return "";
}

// One URDF link as a LinkModel: inertia, shapes and the joint from its parent.
LinkModel ReadLink(const urdf::Link& link, int parent, const std::string& file) {
  const std::string where = file + ": link '" + link.name + "'";
  LinkModel m;
  m.name = link.name;
  m.parent = parent;
  if (!link.inertial) throw std::runtime_error(where + " has no <inertial>");
  if (!std::isfinite(link.inertial->mass) || !(link.inertial->mass > 0))
    throw std::runtime_error(where + ": " +
                             InertialProblem(*link.inertial, Eigen::Vector3d::Zero()));
  for (double v : {link.inertial->ixx, link.inertial->ixy, link.inertial->ixz, link.inertial->iyy,
                   link.inertial->iyz, link.inertial->izz})
    if (!std::isfinite(v))  // before the eigensolver, which would make NaNs of it
      throw std::runtime_error(where + ": " +
                               InertialProblem(*link.inertial, Eigen::Vector3d::Zero()));
  SetInertia(*link.inertial, m);
  if (const std::string problem = InertialProblem(*link.inertial, m.inertia_B); !problem.empty())
    throw std::runtime_error(where + ": " + problem);
  for (const auto& c : link.collision_array)
    if (c && c->geometry) m.collisions.push_back(ToPrimitive(*c->geometry, c->origin, where));
  for (const auto& v : link.visual_array) {
    if (!v || !v->geometry) continue;
    Primitive p = ToPrimitive(*v->geometry, v->origin, where);
    if (v->material)
      p.rgba = {v->material->color.r, v->material->color.g, v->material->color.b,
                v->material->color.a};
    m.visuals.push_back(p);
  }
  if (const auto& j = link.parent_joint) SetParentJoint(*j, file, m);
  return m;
}

// Appends `link` and, depth first, everything below it: parents before children.
void AddLinkTree(const urdf::LinkConstSharedPtr& link, int parent, const std::string& file,
                 RobotModel& model) {
  LinkModel m = ReadLink(*link, parent, file);
  const int index = static_cast<int>(model.links.size());
  model.links.push_back(std::move(m));
  for (const auto& child : link->child_links) AddLinkTree(child, index, file, model);
}

// The joints of spec.joint_order, each on the revolute link the URDF names it on.
void AddJoints(const robots::RobotSpec& spec, const std::string& file, RobotModel& model) {
  for (const auto& name : spec.joint_order) {
    JointModel j;
    j.name = name;
    for (size_t i = 0; i < model.links.size(); ++i)
      if (model.links[i].joint_name == name) j.link = static_cast<int>(i);
    if (j.link < 0)
      throw std::runtime_error(file + ": joint '" + name + "' of " +
                               (spec.dir / "robot.json").string() +
                               " joint_order is not in the URDF");
    if (model.links[j.link].joint_type != JointType::kRevolute)
      throw std::runtime_error(file + ": joint '" + name + "' in joint_order is not revolute");
    j.actuator = spec.actuators.at(name);
    j.default_rad = spec.default_pose_rad.at(name);
    model.joints.push_back(j);
  }
}

// The index of a link robot.json names (`what`: "foot", ...); throws when the URDF lacks it.
int SpecLinkIndex(const RobotModel& model, const std::string& name, const char* what,
                  const std::string& file) {
  const int i = model.LinkIndex(name);
  if (i < 0)
    throw std::runtime_error((model.spec.dir / "robot.json").string() + ": " + what + " link '" +
                             name + "' is not in " + file);
  return i;
}

}  // namespace

double RobotModel::TotalMass() const {
  double m = 0;
  for (const auto& l : links) m += l.mass_kg;
  return m;
}

int RobotModel::LinkIndex(const std::string& name) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == name) return static_cast<int>(i);
  return -1;
}

int RobotModel::JointIndex(const std::string& name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<Eigen::Isometry3d> RobotModel::LinkPoses(const Eigen::Isometry3d& X_WR,
                                                     const Eigen::VectorXd& q) const {
  std::vector<double> q_link(links.size(), 0.0);
  for (size_t j = 0; j < joints.size(); ++j) q_link[joints[j].link] = q[j];
  std::vector<Eigen::Isometry3d> X_WL(links.size());
  for (size_t i = 0; i < links.size(); ++i) {
    const LinkModel& l = links[i];
    if (l.parent < 0) {
      X_WL[i] = X_WR;
      continue;
    }
    Eigen::Isometry3d X_PL = l.X_PL_zero;
    if (l.joint_type == JointType::kRevolute) X_PL.rotate(Eigen::AngleAxisd(q_link[i], l.axis_L));
    X_WL[i] = X_WL[l.parent] * X_PL;
  }
  return X_WL;
}

RobotModel BuildRobotModel(const robots::RobotSpec& spec) {
  const std::string file = spec.urdf.string();
  const auto urdf = ParseUrdf(spec.urdf);
  RobotModel model;
  model.spec = spec;

  // every link must hang off the single root; urdfdom rejects two roots, but a link can also
  // be named by no joint at all when it is the only one besides the root
  AddLinkTree(urdf->getRoot(), -1, file, model);
  if (model.links.size() != urdf->links_.size()) {
    for (const auto& [name, link] : urdf->links_)
      if (model.LinkIndex(name) < 0)
        throw std::runtime_error(file + ": link '" + name +
                                 "' is not connected to the root link '" + urdf->getRoot()->name +
                                 "'");
  }

  AddJoints(spec, file, model);
  for (const auto& f : spec.feet)
    model.foot_links.push_back(SpecLinkIndex(model, f.link, "foot", file));
  model.termination_sets["base"];  // always there, empty when robot.json lists none
  for (const auto& [name, links] : spec.termination_contact_sets) {
    std::vector<int>& set = model.termination_sets[name];
    for (const auto& t : links) set.push_back(SpecLinkIndex(model, t, "termination contact", file));
  }
  return model;
}

RobotModel LoadRobotModel(const std::filesystem::path& robots_dir, const std::string& name) {
  return BuildRobotModel(robots::LoadRobotByName(robots_dir, name));
}

}  // namespace solobench::sim
