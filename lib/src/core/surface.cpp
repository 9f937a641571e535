#include "sparsedg/core/surface.h"

#include <Eigen/Geometry>
#include <cmath>

#include "sparsedg/core/errors.h"

namespace sdg {

namespace {

// Empty if every entry of the M x 3 table is -1 or in [0, count), else what is wrong.
std::string tableInconsistency(const Triangles& table, Eigen::Index triangles, Eigen::Index count, const std::string& name,
                               const std::string& what) {
    if (table.rows() == 0) return {};
    if (table.rows() != triangles)
        return name + " has " + std::to_string(table.rows()) + " rows, expected M = " + std::to_string(triangles) + " triangles";
    for (Eigen::Index t = 0; t < table.rows(); ++t)
        for (int c = 0; c < 3; ++c)
            if (table(t, c) < -1 || table(t, c) >= count)
                return name + ": corner " + std::to_string(c) + " of triangle " + std::to_string(t) + " refers to " + what + " " +
                       std::to_string(table(t, c)) + " of " + std::to_string(count);
    return {};
}

}  // namespace

bool Surface::operator==(const Surface& o) const {
    return texcoords.rows() == o.texcoords.rows() && texcoords == o.texcoords && cornerTexcoords.rows() == o.cornerTexcoords.rows() &&
           cornerTexcoords == o.cornerTexcoords && cornerNormals.rows() == o.cornerNormals.rows() && cornerNormals == o.cornerNormals &&
           normalCount == o.normalCount && materials == o.materials && triangleMaterials == o.triangleMaterials &&
           materialLibraries == o.materialLibraries && polygonSizes == o.polygonSizes && sourceVertices == o.sourceVertices &&
           groupLines == o.groupLines;
}

std::string surfaceInconsistency(const Surface& s, Eigen::Index vertexCount, const Triangles& faces) {
    const Eigen::Index M = faces.rows();
    if (!s.texcoords.allFinite()) return "/surface/texcoords holds a NaN or infinite value";
    std::string problem = tableInconsistency(s.cornerTexcoords, M, s.texcoords.rows(), "/surface/corner_texcoords", "texture coordinate");
    if (!problem.empty()) return problem;
    if (s.normalCount < 0) return "/surface/normal_count is negative";
    problem = tableInconsistency(s.cornerNormals, M, s.normalCount, "/surface/corner_normals", "normal");
    if (!problem.empty()) return problem;
    if (!s.triangleMaterials.empty()) {
        if (static_cast<Eigen::Index>(s.triangleMaterials.size()) != M)
            return "/surface/triangle_materials has " + std::to_string(s.triangleMaterials.size()) + " entries, expected M = " +
                   std::to_string(M);
        for (size_t t = 0; t < s.triangleMaterials.size(); ++t)
            if (s.triangleMaterials[t] < -1 || s.triangleMaterials[t] >= static_cast<int>(s.materials.size()))
                return "/surface/triangle_materials: triangle " + std::to_string(t) + " has material " +
                       std::to_string(s.triangleMaterials[t]) + " of " + std::to_string(s.materials.size());
    } else if (!s.materials.empty()) {
        return "/surface/materials without /surface/triangle_materials";
    }
    for (const std::string& m : s.materials)
        if (m.empty()) return "/surface/materials holds an empty name";
    for (const MaterialLibrary& l : s.materialLibraries)
        if (l.name.empty()) return "/surface/material_libraries holds an empty name";
    if (!s.polygonSizes.empty()) {
        Eigen::Index triangles = 0;
        for (int n : s.polygonSizes) {
            if (n < 3) return "/surface/polygon_sizes holds a polygon of " + std::to_string(n) + " corners";
            triangles += n - 2;
            if (triangles > M) break;
        }
        if (triangles != M)
            return "/surface/polygon_sizes make " + (triangles > M ? "more than " + std::to_string(M) : std::to_string(triangles)) +
                   " triangles, the mesh has M = " + std::to_string(M);
    }
    for (size_t i = 0; i < s.sourceVertices.size(); ++i)
        if (s.sourceVertices[i] < -1 || s.sourceVertices[i] >= vertexCount)
            return "/surface/source_vertices: file vertex " + std::to_string(i) + " maps to vertex " + std::to_string(s.sourceVertices[i]) +
                   " of " + std::to_string(vertexCount);
    // Group lines stand between faces: at most the face count, in order, each one o, g or s line.
    const Eigen::Index polygons = s.polygonSizes.empty() ? M : static_cast<Eigen::Index>(s.polygonSizes.size());
    for (size_t i = 0; i < s.groupLines.size(); ++i) {
        const GroupLine& g = s.groupLines[i];
        const bool keyed = g.line.size() >= 1 && (g.line[0] == 'o' || g.line[0] == 'g' || g.line[0] == 's') &&
                           (g.line.size() == 1 || g.line[1] == ' ' || g.line[1] == '\t');
        if (!keyed || g.line.find('\n') != std::string::npos || g.line.find('\r') != std::string::npos)
            return "/surface/group_lines: line " + std::to_string(i) + " is not one o, g or s line";
        if (g.polygon < 0 || g.polygon > polygons || (i > 0 && g.polygon < s.groupLines[i - 1].polygon))
            return "/surface/group_line_faces: line " + std::to_string(i) + " stands before face " + std::to_string(g.polygon) +
                   " of " + std::to_string(polygons) + " (or out of order)";
    }
    return {};
}

std::vector<int> polygonFirstTriangles(const Surface& surface, Eigen::Index triangleCount) {
    std::vector<int> first;
    if (surface.polygonSizes.empty()) {
        first.resize(static_cast<size_t>(triangleCount));
        for (Eigen::Index t = 0; t < triangleCount; ++t) first[static_cast<size_t>(t)] = static_cast<int>(t);
        return first;
    }
    Eigen::Index t = 0;
    first.reserve(surface.polygonSizes.size());
    for (int n : surface.polygonSizes) {
        if (n < 3 || t + n - 2 > triangleCount) throw Error("the polygon sizes do not match the " + std::to_string(triangleCount) + " triangles");
        first.push_back(static_cast<int>(t));
        t += n - 2;
    }
    if (t != triangleCount) throw Error("the polygon sizes do not match the " + std::to_string(triangleCount) + " triangles");
    return first;
}

Positions slotNormals(const Positions& vertices, const Triangles& faces, const Triangles& cornerSlots, int slotCount) {
    Positions sums = Positions::Zero(slotCount, 3);
    for (Eigen::Index t = 0; t < faces.rows() && t < cornerSlots.rows(); ++t) {
        const Eigen::Vector3d a = vertices.row(faces(t, 0)).transpose(), b = vertices.row(faces(t, 1)).transpose(),
                              c = vertices.row(faces(t, 2)).transpose();
        const Eigen::RowVector3d weighted = (b - a).cross(c - a).transpose();  // twice the area times the unit normal
        for (int k = 0; k < 3; ++k) {
            const int slot = cornerSlots(t, k);
            if (slot >= 0 && slot < slotCount) sums.row(slot) += weighted;
        }
    }
    for (Eigen::Index s = 0; s < sums.rows(); ++s) {
        const double length = sums.row(s).norm();
        if (length > 0 && std::isfinite(length)) sums.row(s) /= length;
        else sums.row(s) << 0, 0, 1;
    }
    return sums;
}

}  // namespace sdg
