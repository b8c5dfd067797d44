#include "yars/load/urdf_model.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <map>
#include <mutex>
#include <set>

#include "common/app.hpp"

namespace yars {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// The colour of the link's first visual material, else neutral grey (URDF colours are optional).
Eigen::Vector4d link_color(const urdf::Link& link) {
  for (const auto& v : link.visual_array)
    if (v && v->material) {
      const auto& c = v->material->color;
      return {c.r, c.g, c.b, c.a};
    }
  return {0.7, 0.7, 0.7, 1.0};
}

// urdfdom reports parse errors through console_bridge; collect them for the exception message
// instead of letting them go to stdout/stderr.
class CaptureLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& xml, const std::string& file) {
  static std::mutex console_mutex;  // console_bridge's handler is process-global
  std::lock_guard lock(console_mutex);
  CaptureLog capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    capture.messages += e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model)
    throw isee::InputError(file + ": not a valid URDF" + (capture.messages.empty() ? "" : ": " + capture.messages));
  return model;
}

Isometry3d to_eigen(const urdf::Pose& p) {
  Isometry3d t = Isometry3d::Identity();
  t.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  t.translation() = Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

Vector3d to_eigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

struct LinkNode {
  urdf::LinkConstSharedPtr link;
  Isometry3d world;  // link frame at the zero configuration
  int group = -1;    // body group (links rigidly connected by fixed joints)
};

struct Group {
  std::string head;  // first link of the group (gives the body its name and orientation)
  Matrix3d rot = Matrix3d::Identity();
  double mass = 0;
  Vector3d moment = Vector3d::Zero();                   // sum m_i c_i (world)
  std::vector<std::pair<Matrix3d, Vector3d>> inertias;  // (world inertia about own COM, COM) per link
  std::vector<double> masses;
  std::vector<Geom> geoms;                              // poses in world frame for now
  std::vector<urdf::JointConstSharedPtr> child_joints;  // non-fixed joints leaving the group
  urdf::JointConstSharedPtr parent_joint;               // non-fixed joint entering the group
  int body = -1;
};

class Builder {
 public:
  Builder(const urdf::ModelInterface& urdf, std::string file, const SideFile& side)
      : urdf_(urdf), file_(std::move(file)), side_(side) {}

  RobotModel build() {
    model_ = side_.defaults;
    model_.name = side_.robot.value_or(urdf_.getName());
    model_.bodies.clear();
    model_.geoms.clear();
    model_.joints.clear();
    model_.dofs.clear();
    check_link_names();
    const auto root = urdf_.getRoot();
    if (!root) fail("has no root link");
    if (root->name == "world")
      fail("root link 'world' (a robot fixed to the world) is not supported; robots are free bodies");
    walk(root, Isometry3d::Identity(), new_group(root->name));
    make_bodies();
    make_joints();
    make_contact_sensors();
    try {
      validate(model_);
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
    return model_;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw isee::InputError(file_ + ": " + what); }

  bool excluded(const std::string& link) const {
    return std::find(side_.exclude_links.begin(), side_.exclude_links.end(), link) != side_.exclude_links.end();
  }

  void check_link_names() const {
    for (const auto& n : side_.exclude_links)
      if (!urdf_.getLink(n)) fail("exclude_links names link '" + n + "', which the URDF does not have");
    for (const auto& n : side_.capsule_links)
      if (!urdf_.getLink(n)) fail("capsule_links names link '" + n + "', which the URDF does not have");
  }

  int new_group(const std::string& head) {
    groups_.push_back({});
    groups_.back().head = head;
    return static_cast<int>(groups_.size()) - 1;
  }

  void add_link(const urdf::LinkConstSharedPtr& link, const Isometry3d& world, int g) {
    Group& group = groups_[g];
    if (link->name == group.head) group.rot = world.linear();
    if (excluded(link->name)) return;
    if (const auto& in = link->inertial) {
      if (!(in->mass >= 0.0)) fail("link '" + link->name + "' has a negative mass");
      if (in->mass > 0.0) {
        const Isometry3d frame = world * to_eigen(in->origin);
        Matrix3d local;
        local << in->ixx, in->ixy, in->ixz, in->ixy, in->iyy, in->iyz, in->ixz, in->iyz, in->izz;
        if (local.diagonal().minCoeff() <= 0.0) fail("link '" + link->name + "' has a non-positive inertia");
        group.mass += in->mass;
        group.moment += in->mass * frame.translation();
        group.inertias.emplace_back(frame.linear() * local * frame.linear().transpose(), frame.translation());
        group.masses.push_back(in->mass);
      }
    }
    const bool capsule =
        std::find(side_.capsule_links.begin(), side_.capsule_links.end(), link->name) != side_.capsule_links.end();
    for (const auto& c : link->collision_array) {
      if (!c || !c->geometry) continue;
      const Isometry3d pose = world * to_eigen(c->origin);
      Geom g;
      g.link = link->name;
      g.rgba = link_color(*link);
      g.pos = pose.translation();
      g.rot = pose.linear();
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*c->geometry);
          g.type = GeomType::Box;
          g.size = to_eigen(b.dim);
          break;
        }
        case urdf::Geometry::SPHERE:
          g.type = GeomType::Sphere;
          g.size = {static_cast<const urdf::Sphere&>(*c->geometry).radius, 0, 0};
          break;
        case urdf::Geometry::CYLINDER: {
          const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
          g.type = capsule ? GeomType::Capsule : GeomType::Cylinder;
          g.size = {cy.radius, cy.length, 0};
          break;
        }
        default:
          fail("link '" + link->name + "' has mesh collision geometry; only box, sphere and cylinder are supported");
      }
      group.geoms.push_back(g);
    }
  }

  void walk(const urdf::LinkConstSharedPtr& link, const Isometry3d& world, int g) {
    nodes_[link->name] = {link, world, g};
    add_link(link, world, g);
    for (const auto& joint : link->child_joints) {
      const auto child = urdf_.getLink(joint->child_link_name);
      const Isometry3d child_world = world * to_eigen(joint->parent_to_joint_origin_transform);
      int cg = g;
      switch (joint->type) {
        case urdf::Joint::FIXED: break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
          cg = new_group(child->name);
          groups_[g].child_joints.push_back(joint);
          groups_[cg].parent_joint = joint;
          break;
        default: fail("joint '" + joint->name + "' is of an unsupported type (only revolute, continuous and fixed)");
      }
      walk(child, child_world, cg);
    }
  }

  // A massless group that only carries a second coaxial-pivot joint becomes part of a universal
  // joint; any other massless group is an error (ODE bodies need mass).
  bool is_universal_link(const Group& g) const {
    if (g.mass > 0.0 || !g.geoms.empty() || !g.parent_joint || g.child_joints.size() != 1) return false;
    const auto& inner = g.child_joints[0];
    const Vector3d p_outer = joint_anchor(*g.parent_joint), p_inner = joint_anchor(*inner);
    return (p_outer - p_inner).norm() < 1e-9 && std::abs(joint_axis(*g.parent_joint).dot(joint_axis(*inner))) < 1e-9;
  }

  Isometry3d joint_frame(const urdf::Joint& j) const {
    return nodes_.at(j.parent_link_name).world * to_eigen(j.parent_to_joint_origin_transform);
  }
  Vector3d joint_anchor(const urdf::Joint& j) const { return joint_frame(j).translation(); }
  Vector3d joint_axis(const urdf::Joint& j) const {
    const Vector3d a = joint_frame(j).linear() * to_eigen(j.axis);
    if (a.norm() < 1e-12) fail("joint '" + j.name + "' has a zero axis");
    return a.normalized();
  }

  void make_bodies() {
    for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
      Group& g = groups_[gi];
      if (g.mass <= 0.0) {
        if (gi == 0) fail("root link '" + g.head + "' (with its fixed children) has no mass");
        if (is_universal_link(g)) continue;
        fail("link '" + g.head +
             "' has no mass; give it an <inertial>, attach it with a fixed joint, or make it the "
             "massless link between two revolute joints with one pivot and perpendicular axes (universal joint)");
      }
      const Vector3d com = g.moment / g.mass;
      Matrix3d inertia = Matrix3d::Zero();  // parallel axis theorem, world frame about the COM
      for (std::size_t i = 0; i < g.inertias.size(); ++i) {
        const Vector3d d = g.inertias[i].second - com;
        inertia += g.inertias[i].first + g.masses[i] * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose());
      }
      Body b;
      b.name = g.head;
      b.mass = g.mass;
      b.pos = com;
      b.rot = g.rot;
      b.inertia = g.rot.transpose() * inertia * g.rot;
      g.body = static_cast<int>(model_.bodies.size());
      model_.bodies.push_back(b);
      for (Geom geom : g.geoms) {
        geom.body = g.body;
        geom.pos = g.rot.transpose() * (geom.pos - com);
        geom.rot = g.rot.transpose() * geom.rot;
        model_.geoms.push_back(geom);
      }
    }
  }

  Dof make_dof(const urdf::Joint& j) const {
    Dof d;
    d.name = j.name;
    if (j.type == urdf::Joint::CONTINUOUS) {
      d.has_stops = false;
      d.lower = -M_PI;
      d.upper = M_PI;
    } else {
      if (!j.limits) fail("joint '" + j.name + "' is revolute but has no <limit>");
      d.lower = j.limits->lower;
      d.upper = j.limits->upper;
      if (!(d.lower < d.upper)) fail("joint '" + j.name + "' has limit lower >= upper");
      if (d.lower < -M_PI || d.upper > M_PI) fail("joint '" + j.name + "' has limits outside [-pi, pi]");
      d.stop_lower = std::max(-M_PI, d.lower - side_.stop_margin_rad);
      d.stop_upper = std::min(M_PI, d.upper + side_.stop_margin_rad);
    }
    if (!j.limits || !(j.limits->effort > 0.0)) fail("joint '" + j.name + "' needs <limit effort> > 0 (N m)");
    if (!(j.limits->velocity > 0.0)) fail("joint '" + j.name + "' needs <limit velocity> > 0 (rad/s)");
    d.max_torque = j.limits->effort;
    d.max_speed = j.limits->velocity;
    return d;
  }

  void make_joints() {
    std::vector<Dof> dofs;  // in URDF tree order, reordered below
    for (const Group& g : groups_) {
      if (g.body < 0 || !g.parent_joint) continue;  // universal links and the root
      const urdf::Joint& inner = *g.parent_joint;
      const Group& parent = groups_[nodes_.at(inner.parent_link_name).group];
      Joint j;
      j.child_body = g.body;
      j.anchor = joint_anchor(inner);
      if (parent.body >= 0) {
        j.type = JointType::Hinge;
        j.parent_body = parent.body;
        j.axis[0] = joint_axis(inner);
        j.dof[0] = static_cast<int>(dofs.size());
        dofs.push_back(make_dof(inner));
      } else {  // parent is a universal link
        const urdf::Joint& outer = *parent.parent_joint;
        j.type = JointType::Universal;
        j.parent_body = groups_[nodes_.at(outer.parent_link_name).group].body;
        j.axis = {joint_axis(outer), joint_axis(inner)};
        j.dof = {static_cast<int>(dofs.size()), static_cast<int>(dofs.size()) + 1};
        dofs.push_back(make_dof(outer));
        dofs.push_back(make_dof(inner));
      }
      for (int a = 0; a < (j.type == JointType::Universal ? 2 : 1); ++a) {
        dofs[j.dof[a]].joint = static_cast<int>(model_.joints.size());
        dofs[j.dof[a]].axis = a;
      }
      model_.joints.push_back(j);
    }
    // Channel order: the side file's motor list (a permutation of all actuated joints) or URDF order.
    std::vector<int> order(dofs.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    if (side_.motors) {
      if (side_.motors->size() != dofs.size())
        fail("the side file lists " + std::to_string(side_.motors->size()) + " motors, the URDF has " +
             std::to_string(dofs.size()) + " revolute/continuous joints");
      std::set<std::string> seen;
      for (std::size_t k = 0; k < order.size(); ++k) {
        const std::string& name = (*side_.motors)[k];
        if (!seen.insert(name).second) fail("motor '" + name + "' is listed twice");
        const auto it = std::find_if(dofs.begin(), dofs.end(), [&](const Dof& d) { return d.name == name; });
        if (it == dofs.end()) fail("motor '" + name + "' is not a revolute/continuous joint of the URDF");
        order[k] = static_cast<int>(it - dofs.begin());
      }
    }
    std::vector<int> new_index(dofs.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      new_index[order[k]] = static_cast<int>(k);
      model_.dofs.push_back(dofs[order[k]]);
    }
    for (Joint& j : model_.joints)
      for (int& d : j.dof)
        if (d >= 0) d = new_index[d];
  }

  void make_contact_sensors() {
    model_.contact_sensors = side_.contact_sensors;
    for (std::size_t i = 0; i < model_.contact_sensors.size(); ++i) {
      const ContactSensor& c = model_.contact_sensors[i];
      if (!urdf_.getLink(c.link))
        fail("contact sensor '" + c.name + "' names link '" + c.link + "', which the URDF does not have");
      if (excluded(c.link))
        fail("contact sensor '" + c.name + "' names link '" + c.link + "', which exclude_links drops");
      int found = 0;
      for (Geom& g : model_.geoms)
        if (g.link == c.link) {
          if (g.contact_sensor >= 0) fail("link '" + c.link + "' has two contact sensors");
          g.contact_sensor = static_cast<int>(i);
          ++found;
        }
      if (found == 0)
        fail("contact sensor '" + c.name + "' names link '" + c.link + "', which has no collision geometry");
    }
  }

  const urdf::ModelInterface& urdf_;
  std::string file_;
  const SideFile& side_;
  RobotModel model_;
  std::vector<Group> groups_;
  std::map<std::string, LinkNode> nodes_;
};

}  // namespace

RobotModel build_robot_model(const std::string& urdf_xml, const std::filesystem::path& urdf_path,
                             const SideFile& side) {
  const std::string file = urdf_path.empty() ? std::string("URDF") : urdf_path.string();
  const auto urdf = parse_urdf(urdf_xml, file);
  return Builder(*urdf, file, side).build();
}

}  // namespace yars
