#include "io/ros/UrdfBody.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

namespace ghostlab::io {

namespace {

using Box = Eigen::AlignedBox3d;

Eigen::Isometry3d isometryOf(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  if (q.squaredNorm() < 1e-12) q = Eigen::Quaterniond::Identity();
  t.linear() = q.normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

/// Bounds of an STL file (binary or ASCII), or nullopt when it cannot be read. Written here:
/// no Debian package outside VTK reads STL, and io/ stays free of VTK.
std::optional<Box> stlBounds(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Box box;
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (n > 0 && 84 + std::uint64_t(n) * 50 == bytes.size()) {
      for (std::uint32_t i = 0; i < n; ++i)
        for (int v = 0; v < 3; ++v) {
          float p[3];
          std::memcpy(p, bytes.data() + 84 + std::size_t(i) * 50 + 12 + 12 * std::size_t(v), 12);
          box.extend(Eigen::Vector3d(p[0], p[1], p[2]));
        }
      return box;
    }
  }
  std::istringstream text(bytes);
  std::string word;
  while (text >> word)
    if (word == "vertex") {
      Eigen::Vector3d p;
      if (!(text >> p.x() >> p.y() >> p.z())) return std::nullopt;
      box.extend(p);
    }
  if (box.isEmpty()) return std::nullopt;
  return box;
}

/// Bounds of a COLLADA (.dae) file's geometry: every <mesh>'s POSITION source, scaled by the
/// file's <unit meter=...>. The scene's node transforms are not applied (meshes exported for
/// URDFs are placed by the URDF's own origin; a file that moves its geometry in its scene gives
/// the geometry's own bounds). Read with tinyxml2, the XML parser urdfdom itself uses.
std::optional<Box> daeBounds(const std::filesystem::path& file) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) return std::nullopt;
  const tinyxml2::XMLElement* root = doc.RootElement();
  double unit = 1.0;
  if (const auto* asset = root->FirstChildElement("asset"))
    if (const auto* u = asset->FirstChildElement("unit")) unit = u->DoubleAttribute("meter", 1.0);
  Box box;
  const auto* geometries = root->FirstChildElement("library_geometries");
  for (const auto* g = geometries ? geometries->FirstChildElement("geometry") : nullptr; g;
       g = g->NextSiblingElement("geometry"))
    for (const auto* mesh = g->FirstChildElement("mesh"); mesh; mesh = mesh->NextSiblingElement("mesh")) {
      // <vertices><input semantic="POSITION" source="#ID"/></vertices> names the positions' <source>.
      const auto* vertices = mesh->FirstChildElement("vertices");
      std::string id;
      for (const auto* in = vertices ? vertices->FirstChildElement("input") : nullptr; in;
           in = in->NextSiblingElement("input"))
        if (in->Attribute("semantic", "POSITION") && in->Attribute("source")) id = in->Attribute("source");
      if (id.size() < 2) continue;
      for (const auto* src = mesh->FirstChildElement("source"); src; src = src->NextSiblingElement("source")) {
        if (!src->Attribute("id") || id.substr(1) != src->Attribute("id")) continue;
        const auto* floats = src->FirstChildElement("float_array");
        if (!floats || !floats->GetText()) continue;
        std::istringstream values(floats->GetText());
        Eigen::Vector3d p;
        while (values >> p.x() >> p.y() >> p.z()) box.extend(unit * p);
      }
    }
  if (box.isEmpty()) return std::nullopt;
  return box;
}

std::optional<std::filesystem::path> meshFile(const std::string& uri) {
  std::string path = uri;
  if (path.rfind("file://", 0) == 0) path.erase(0, 7);
  if (path.rfind("package://", 0) == 0) {
    // package://PKG/rest: looked up in $ROS_PACKAGE_PATH, as roslib does.
    const std::string rest = path.substr(10);
    const char* env = std::getenv("ROS_PACKAGE_PATH");
    if (!env) return std::nullopt;
    std::stringstream dirs(env);
    std::string dir;
    while (std::getline(dirs, dir, ':'))
      if (!dir.empty() && std::filesystem::exists(std::filesystem::path(dir) / rest)) return std::filesystem::path(dir) / rest;
    return std::nullopt;
  }
  if (path.empty() || path.front() != '/') return std::nullopt;
  return std::filesystem::path(path);
}

/// The shape's bounds in its own frame, or nullopt with the reason in `why`.
std::optional<Box> shapeBounds(const urdf::Geometry& g, std::string& why) {
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& d = static_cast<const urdf::Box&>(g).dim;
      const Eigen::Vector3d h(0.5 * d.x, 0.5 * d.y, 0.5 * d.z);
      return Box(-h, h);
    }
    case urdf::Geometry::CYLINDER: {  // axis along z
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      const Eigen::Vector3d h(c.radius, c.radius, 0.5 * c.length);
      return Box(-h, h);
    }
    case urdf::Geometry::SPHERE: {
      const double r = static_cast<const urdf::Sphere&>(g).radius;
      return Box(Eigen::Vector3d::Constant(-r), Eigen::Vector3d::Constant(r));
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      const auto file = meshFile(m.filename);
      std::optional<Box> b;
      if (file) {
        std::string ext = file->extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
        b = ext == ".dae" ? daeBounds(*file) : stlBounds(*file);
      }
      if (!b) {
        why = "mesh " + m.filename + " not readable (STL and COLLADA files by path, file:// or package:// are)";
        return std::nullopt;
      }
      const Eigen::Vector3d s(m.scale.x, m.scale.y, m.scale.z);
      Box scaled;
      scaled.extend(b->min().cwiseProduct(s));
      scaled.extend(b->max().cwiseProduct(s));
      return scaled;
    }
  }
  why = "an unknown geometry";
  return std::nullopt;
}

Box transformed(const Box& b, const Eigen::Isometry3d& t) {
  Box out;
  for (int c = 0; c < 8; ++c) out.extend(t * b.corner(static_cast<Box::CornerType>(c)));
  return out;
}

}  // namespace

UrdfRobot readUrdf(const std::string& xml, const std::string& source) {
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ": not a valid URDF (" + e.what() + ")");
  }
  if (!model || !model->getRoot()) throw std::runtime_error(source + ": not a valid URDF (urdfdom could not parse it)");
  UrdfRobot out;
  out.name = model->getName();
  urdf::LinkConstSharedPtr base = model->getLink("base_link");
  if (!base) base = model->getRoot();
  out.baseLink = base->name;
  urdf::LinkConstSharedPtr footprint = model->getLink("base_footprint");

  // Every joint at its zero position, so the sensor frames hang off the base link.
  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  for (const auto& l : links)
    if (l->parent_joint)
      out.joints.push_back({l->parent_joint->parent_link_name, l->parent_joint->child_link_name,
                            isometryOf(l->parent_joint->parent_to_joint_origin_transform), 0.0});

  Box body;
  std::function<void(const urdf::LinkConstSharedPtr&, const Eigen::Isometry3d&)> visit =
      [&](const urdf::LinkConstSharedPtr& link, const Eigen::Isometry3d& baseFromLink) {
        for (const auto& c : link->collision_array) {
          if (!c || !c->geometry) continue;
          std::string why;
          const auto b = shapeBounds(*c->geometry, why);
          if (!b) {
            out.skipped.push_back(link->name + ": " + why);
            continue;
          }
          body.extend(transformed(*b, baseFromLink * isometryOf(c->origin)));
          ++out.shapes;
        }
        for (const auto& child : link->child_links)
          visit(child, baseFromLink * isometryOf(child->parent_joint->parent_to_joint_origin_transform));
      };
  visit(base, Eigen::Isometry3d::Identity());
  if (out.shapes == 0) return out;

  // Heights from the floor: base_footprint (on the floor by convention) when it is the
  // base link's parent, else the base link itself.
  double floorInBase = 0;
  if (footprint && base->parent_joint && base->parent_joint->parent_link_name == footprint->name)
    floorInBase = -base->parent_joint->parent_to_joint_origin_transform.position.z;
  RobotBody rb;
  const double hx = std::max(std::abs(body.min().x()), std::abs(body.max().x()));
  const double hy = std::max(std::abs(body.min().y()), std::abs(body.max().y()));
  const double z0 = std::max(0.0, body.min().z() - floorInBase);
  const double z1 = std::max(z0, body.max().z() - floorInBase);
  rb.size = Eigen::Vector3f(float(2 * hx), float(2 * hy), float(z1 - z0));
  rb.wheelClearance = float(z0);
  rb.mastSize = Eigen::Vector3f::Zero();  // the box holds the whole robot, sensors included
  rb.beaconRadius = 0;
  rb.beaconHeight = 0;
  out.body = rb;
  return out;
}

}  // namespace ghostlab::io
