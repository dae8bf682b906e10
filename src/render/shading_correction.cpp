#include "render/shading_correction.h"

#include <algorithm>
#include <cmath>

namespace ps {

double adjoint_shading_correction(const Vec3& wo, const Vec3& wi, const Vec3& ns, const Vec3& ng) {
  double numerator = std::abs(double(dot(wo, ns))) * std::abs(double(dot(wi, ng)));
  double denominator = std::abs(double(dot(wo, ng))) * std::abs(double(dot(wi, ns)));
  if (!(denominator > 0)) return 0.0;
  return numerator / denominator;
}

double shading_cosine_ratio(const Vec3& w, const Vec3& ns, const Vec3& ng) {
  double cos_g = std::abs(double(dot(w, ng)));
  if (!(cos_g > 0)) return 0.0;
  return std::max(0.0, double(dot(w, ns))) / cos_g;
}

}  // namespace ps
