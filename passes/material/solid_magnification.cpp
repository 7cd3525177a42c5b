#include "passes/material/solid_magnification.h"

#include <glm/glm.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace texel {

bool solidVolumeMagnified(const ViewCamera& view, VkExtent2D extent, const glm::mat4& model,
                          const Bounds& objectBounds, float texelsPerUnit) {
    const glm::vec3 size = objectBounds.size();
    int flat = -1;
    for (int k = 0; k < 3 && flat < 0; ++k)
        if (size[k] == 0.0f) flat = k;
    if (flat < 0 || extent.width == 0 || extent.height == 0 || !(texelsPerUnit > 0.0f))
        return false;
    // A perspective projection: clip w = -view z (an oblique near plane changes only the third
    // row, Vulkan's y flip only the sign of [1][1]).
    const glm::mat4& p = view.projection;
    if (p[2][3] != -1.0f || p[3][3] != 0.0f || p[0][0] == 0.0f || p[1][1] == 0.0f) return false;
    // The largest angle a pixel subtends: at the centre, 2 tan(fov / 2) / pixels on each axis.
    const double pixelAngle = std::max(2.0 / (std::abs(double(p[0][0])) * extent.width),
                                       2.0 / (std::abs(double(p[1][1])) * extent.height));
    const glm::dmat3 a(glm::mat3{model});
    if (!(std::abs(glm::determinant(a)) > 1e-12)) return false;
    const glm::dmat3 inverse = glm::inverse(a);
    // A world step within the plane, a A_i + b A_j (A's columns of the two in-plane axes), is
    // the object step (a, b): its length is at most the world one over the smallest singular
    // value of [A_i A_j], the root of its Gram matrix's smaller eigenvalue.
    const glm::dvec3 ai = a[(flat + 1) % 3], aj = a[(flat + 2) % 3];
    const double gii = glm::dot(ai, ai), gjj = glm::dot(aj, aj), gij = glm::dot(ai, aj);
    const double trace = gii + gjj, det = gii * gjj - gij * gij;
    const double smallest = 0.5 * (trace - std::sqrt(std::max(trace * trace - 4.0 * det, 0.0)));
    if (!(smallest > 1e-24)) return false;
    const double objectPerWorld = 1.0 / std::sqrt(smallest);
    // The plane in world space: through a corner, normal (A^-T) e_flat.
    glm::dvec3 objectNormal(0.0);
    objectNormal[flat] = 1.0;
    const glm::dvec3 normal = glm::normalize(glm::transpose(inverse) * objectNormal);
    const glm::dvec3 eye(view.position);
    const glm::dvec3 origin(model * glm::vec4(objectBounds.min, 1.0f));
    const double h = std::abs(glm::dot(normal, eye - origin));
    if (!(h > 0.0)) return false;
    double farthest2 = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 c((corner & 1) ? objectBounds.max.x : objectBounds.min.x,
                          (corner & 2) ? objectBounds.max.y : objectBounds.min.y,
                          (corner & 4) ? objectBounds.max.z : objectBounds.min.z);
        const glm::dvec3 d = glm::dvec3(model * glm::vec4(c, 1.0f)) - eye;
        farthest2 = std::max(farthest2, glm::dot(d, d));
    }
    const double texels = farthest2 / h * pixelAngle * objectPerWorld * texelsPerUnit;
    return texels <= 0.5;
}

} // namespace texel
