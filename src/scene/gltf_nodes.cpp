#include "scene/gltf_nodes.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "math/real.h"
#include "scene/gltf_error.h"

namespace ps {
namespace {

std::string node_name(int index) { return "node " + std::to_string(index); }

double dot3(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm3(const Vec3d& a) { return std::sqrt(dot3(a, a)); }

// Section 3.5.3: the matrix is column-major, element (row i, column j) at
// 4 j + i. It must be affine: a last row other than 0 0 0 1 would be a
// projective map (and is what a row-major misreading produces).
Affine from_matrix(const std::vector<double>& c, int node_index, const std::string& path) {
  if (c.size() != 16)
    throw gltf_error(path, node_name(node_index) + " has a matrix of " + std::to_string(c.size()) +
                               " numbers, not 16");
  // Exporters print matrices in decimal, so the exact zeros and one may be
  // off in the last digits.
  constexpr double kTolerance = 1e-6;
  if (std::abs(c[3]) > kTolerance || std::abs(c[7]) > kTolerance || std::abs(c[11]) > kTolerance ||
      !(std::abs(c[15] - 1) <= kTolerance))
    throw gltf_error(path, node_name(node_index) + "'s matrix is not affine (its last row is not 0 0 0 1)");
  Affine m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m.a[i][j] = c[size_t(4 * j + i)];
    m.t[i] = c[size_t(12 + i)];
  }
  return m;
}

void check_length(const std::vector<double>& v, size_t expected, const char* what, int node_index,
                  const std::string& path) {
  if (!v.empty() && v.size() != expected)
    throw gltf_error(path, node_name(node_index) + "'s " + what + " has " + std::to_string(v.size()) +
                               " numbers, not " + std::to_string(expected));
}

// T * R * S, the rotation a quaternion stored x y z w.
Affine from_trs(const tinygltf::Node& node, int node_index, const std::string& path) {
  check_length(node.translation, 3, "translation", node_index, path);
  check_length(node.rotation, 4, "rotation", node_index, path);
  check_length(node.scale, 3, "scale", node_index, path);
  double x = 0, y = 0, z = 0, w = 1;
  if (!node.rotation.empty()) {
    const auto& q = node.rotation;
    double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    // Files store unit quaternions to a few digits (Cameras.gltf's has length
    // 1.0000015): normalize rather than refuse, but a zero one has no rotation.
    if (!(std::isfinite(len) && len > 0))
      throw gltf_error(path, node_name(node_index) + "'s rotation is not a nonzero, finite quaternion");
    x = q[0] / len, y = q[1] / len, z = q[2] / len, w = q[3] / len;
  }
  const double r[3][3] = {
      {1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
      {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
      {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)},
  };
  double s[3] = {1, 1, 1};
  if (!node.scale.empty()) s[0] = node.scale[0], s[1] = node.scale[1], s[2] = node.scale[2];
  Affine m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m.a[i][j] = r[i][j] * s[j];  // R * S scales the columns
    m.t[i] = node.translation.empty() ? 0.0 : node.translation[size_t(i)];
  }
  return m;
}

}  // namespace

Affine node_local_transform(const tinygltf::Node& node, int node_index, const std::string& path) {
  Affine m = node.matrix.empty() ? from_trs(node, node_index, path) : from_matrix(node.matrix, node_index, path);
  if (!is_finite(m)) throw gltf_error(path, node_name(node_index) + "'s transform is not finite");
  return m;
}

Camera place_camera(const tinygltf::Camera& camera, int camera_index, const Affine& world,
                    int node_index, const std::string& path) {
  std::string name = "camera " + std::to_string(camera_index);
  double yfov = camera.perspective.yfov;
  std::ostringstream s;
  s.precision(9);  // every digit a float has: 3.14159263 is not pi
  if (!(std::isfinite(yfov) && yfov > 0 && yfov < kPiD)) {
    s << name << " has yfov " << yfov << "; it must lie in (0, pi)";
    throw gltf_error(path, s.str());
  }
  // The camera uses yfov as a float (camera_raster's tan(yfov / 2), the
  // same expression here): a double just below pi rounds to the float above
  // it, whose half's tangent is negative (an upside-down image), and a tiny
  // one to 0 or a subnormal (a camera seeing one point).
  const Real yfov_float = Real(yfov);
  const Real tan_half = std::tan(yfov_float * Real(0.5));
  if (!(yfov_float >= std::numeric_limits<Real>::min() && tan_half > 0 && std::isfinite(tan_half))) {
    s << name << " has yfov " << yfov << ", which the renderer's float makes " << yfov_float
      << "; it must lie in (0, pi)";
    throw gltf_error(path, s.str());
  }
  // tinygltf stores 0 when aspectRatio is absent: "use the image's".
  double aspect = camera.perspective.aspectRatio;
  if (!(std::isfinite(aspect) && aspect >= 0))
    throw gltf_error(path, name + " has a negative or non-finite aspectRatio");

  Vec3d position = apply_to_point(world, Vec3d{0, 0, 0});
  Vec3d forward = apply_to_vector(world, Vec3d{0, 0, -1});
  Vec3d up = apply_to_vector(world, Vec3d{0, 1, 0});
  std::string collapsed = node_name(node_index) + "'s transform collapses the view directions of " + name;
  double forward_length = norm3(forward);
  if (!(forward_length > 0)) throw gltf_error(path, collapsed);
  for (double& v : forward) v /= forward_length;
  // Gram-Schmidt: a non-uniform scale above the camera skews up against
  // forward; keep only its part orthogonal to forward.
  double up_length = norm3(up);
  double along = dot3(up, forward);
  for (int i = 0; i < 3; ++i) up[size_t(i)] -= along * forward[size_t(i)];
  double orthogonal_length = norm3(up);
  // Relative to up's own length: what is left of a parallel up is rounding.
  if (!(orthogonal_length > 1e-9 * up_length)) throw gltf_error(path, collapsed);
  for (double& v : up) v /= orthogonal_length;

  Camera cam;
  cam.position = Vec3(Real(position[0]), Real(position[1]), Real(position[2]));
  if (!is_finite(cam.position))
    throw gltf_error(path, node_name(node_index) + " places " + name + " at a non-finite position");
  cam.forward = Vec3(Real(forward[0]), Real(forward[1]), Real(forward[2]));
  cam.up = Vec3(Real(up[0]), Real(up[1]), Real(up[2]));
  // forward x up even under a mirroring transform: the image is not mirrored.
  cam.right = normalize(cross(cam.forward, cam.up));
  cam.yfov = Real(yfov);
  cam.aspect_ratio = Real(aspect);
  cam.name = camera.name.empty() ? name : camera.name;
  return cam;
}

}  // namespace ps
