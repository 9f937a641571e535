// The procedural creature of creature.h: a quad lattice box, limbs extruded from patches of it.
#include "creature.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

#include "sparsedg/io/atomic_file.h"
#include "sparsedg/io/obj_file.h"

namespace sdg::test {

namespace {

constexpr double kCell = 0.1;               // body lattice spacing
constexpr int kCells[3] = {24, 10, 8};      // body 2.4 x 1.0 x 0.8, centred at the origin
constexpr double kRingSpacing = 0.035;      // along a limb
constexpr double kBlendHalfWidth = 0.06;    // a joint bends over +-6 cm around it

using Quad = std::array<int, 4>;  // counter-clockwise seen from outside

struct Joint {
    double at;             // distance from the limb's root along its axis
    Eigen::Vector3d axis;  // bending axis (unit)
};

struct Limb {
    std::string name;
    int faceAxis, faceSide;  // the body face it grows from (outward normal +-e_axis)
    int b0, nb, c0, nc;      // patch of body cells on that face (b, c = the face's two axes)
    double length, rootRadius, tipRadius;
    std::vector<Joint> joints;  // proximal first
};

// Vertices and quads of the whole creature, with per-vertex part and limb-axis coordinate.
struct Builder {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<int> part;
    std::vector<Quad> quads;
    std::map<std::array<int, 3>, int> lattice;          // body vertex by lattice coordinates
    std::map<std::array<int, 4>, size_t> bodyQuad;      // (axis, side, ib, ic) -> quad index

    int addVertex(const Eigen::Vector3d& p, int partIndex) {
        vertices.push_back(p);
        part.push_back(partIndex);
        return static_cast<int>(vertices.size()) - 1;
    }

    int latticeVertex(const std::array<int, 3>& ijk) {
        const auto it = lattice.find(ijk);
        if (it != lattice.end()) return it->second;
        Eigen::Vector3d p;
        for (int a = 0; a < 3; ++a) p(a) = kCell * (ijk[a] - kCells[a] / 2.0);
        return lattice[ijk] = addVertex(p, 0);
    }

    // The box surface as quads, as tests/support.cpp's box() orients its triangles.
    void buildBody() {
        for (int a = 0; a < 3; ++a) {
            const int b = (a + 1) % 3, c = (a + 2) % 3;
            for (int side = 0; side < 2; ++side)
                for (int ib = 0; ib < kCells[b]; ++ib)
                    for (int ic = 0; ic < kCells[c]; ++ic) {
                        auto at = [&](int db, int dc) {
                            std::array<int, 3> p{};
                            p[static_cast<size_t>(a)] = side * kCells[a];
                            p[static_cast<size_t>(b)] = ib + db;
                            p[static_cast<size_t>(c)] = ic + dc;
                            return latticeVertex(p);
                        };
                        const int v00 = at(0, 0), v10 = at(1, 0), v01 = at(0, 1), v11 = at(1, 1);
                        bodyQuad[{a, side, ib, ic}] = quads.size();
                        // (b, c, a) is right-handed: counter-clockwise in (b, c) faces +a.
                        quads.push_back(side == 1 ? Quad{v00, v10, v11, v01} : Quad{v00, v01, v11, v10});
                    }
        }
    }

    // Replaces the limb's patch by a tube of rings ending in a domed cap (the patch's own grid);
    // the new vertices belong to part `partIndex`. Returns the patch centre, the limb's root.
    Eigen::Vector3d extrude(const Limb& limb, int partIndex) {
        const int a = limb.faceAxis;
        Eigen::Vector3d normal = Eigen::Vector3d::Zero();
        normal(a) = limb.faceSide == 1 ? 1.0 : -1.0;
        std::vector<Quad> patch;
        std::vector<size_t> removed;
        for (int ib = limb.b0; ib < limb.b0 + limb.nb; ++ib)
            for (int ic = limb.c0; ic < limb.c0 + limb.nc; ++ic) {
                const size_t q = bodyQuad.at({a, limb.faceSide, ib, ic});
                patch.push_back(quads[q]);
                removed.push_back(q);
            }
        // The patch's boundary loop, in the patch's orientation: directed edges whose reverse is
        // not in the patch.
        std::map<std::pair<int, int>, int> directed;
        for (const Quad& q : patch)
            for (int i = 0; i < 4; ++i) directed[{q[static_cast<size_t>(i)], q[static_cast<size_t>((i + 1) % 4)]}] = 1;
        std::map<int, int> next;
        for (const auto& [edge, unused] : directed)
            if (!directed.count({edge.second, edge.first})) next[edge.first] = edge.second;
        std::vector<int> loop{next.begin()->first};
        while (true) {
            const int v = next.at(loop.back());
            if (v == loop.front()) break;
            loop.push_back(v);
        }
        if (loop.size() != next.size()) throw std::logic_error("creature: patch boundary is not one loop");
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        for (int v : loop) centre += vertices[static_cast<size_t>(v)];
        centre /= static_cast<double>(loop.size());

        // Drop the patch's quads (from the back, so that the indices stay valid).
        std::sort(removed.rbegin(), removed.rend());
        for (size_t q : removed) quads.erase(quads.begin() + static_cast<std::ptrdiff_t>(q));
        bodyQuad.clear();  // the indices moved: rebuilt before the next extrusion

        const size_t m = loop.size();
        std::vector<Eigen::Vector3d> offset(m), direction(m);
        for (size_t j = 0; j < m; ++j) {
            offset[j] = vertices[static_cast<size_t>(loop[j])] - centre;
            direction[j] = offset[j].normalized();
        }
        const int rings = static_cast<int>(std::ceil(limb.length / kRingSpacing));
        auto radius = [&](double s) { return limb.rootRadius + (limb.tipRadius - limb.rootRadius) * s / limb.length; };
        std::vector<int> previous = loop;
        for (int i = 1; i <= rings; ++i) {
            const double s = limb.length * i / rings;
            const double t = std::min(1.0, i / 3.0);  // square patch outline to a circle over 3 rings
            std::vector<int> ring(m);
            for (size_t j = 0; j < m; ++j)
                ring[j] = addVertex(centre + s * normal + (1 - t) * offset[j] + t * radius(s) * direction[j], partIndex);
            for (size_t j = 0; j < m; ++j) {
                const size_t k = (j + 1) % m;
                quads.push_back({previous[j], previous[k], ring[k], ring[j]});
            }
            previous = ring;
        }
        // Cap: the patch's grid with its boundary on the last ring and a dome inside; the patch's
        // interior vertices move there (so that none is left unused on the body).
        std::map<int, int> capVertex;
        for (size_t j = 0; j < m; ++j) capVertex[loop[j]] = previous[j];
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        const double halfB = 0.5 * kCell * limb.nb, halfC = 0.5 * kCell * limb.nc;
        const double tip = limb.tipRadius;
        for (const Quad& q : patch) {
            Quad capped{};
            for (size_t i = 0; i < 4; ++i) {
                const int v = q[i];
                auto it = capVertex.find(v);
                if (it == capVertex.end()) {
                    const Eigen::Vector3d o = vertices[static_cast<size_t>(v)] - centre;
                    const double rho = std::max(std::abs(o(b)) / halfB, std::abs(o(c)) / halfC);
                    const Eigen::Vector3d dir = o.norm() > 0 ? Eigen::Vector3d(o.normalized()) : Eigen::Vector3d::Zero();
                    vertices[static_cast<size_t>(v)] =
                        centre + (limb.length + 0.6 * tip * (1 - rho * rho)) * normal + rho * tip * dir;
                    part[static_cast<size_t>(v)] = partIndex;
                    it = capVertex.emplace(v, v).first;
                }
                capped[i] = it->second;
            }
            quads.push_back(capped);
        }
        return centre;
    }
};

// A smooth curve through 0 at t = 0: A (sin(2 pi f t + phase) - sin(phase)).
double wave(double amplitude, double cycles, double phase, double t) {
    return amplitude * (std::sin(2 * M_PI * cycles * t + phase) - std::sin(phase));
}

// The joint angles at time t in [0, 1], in the order of the limbs' joints.
std::vector<double> jointAngles(double t) {
    const double frontLeftHip = wave(0.5, 2.0, 0.0, t);
    return {
        frontLeftHip,                                              // front-left hip
        wave(0.6, 1.7, 0.5, t),                                    // front-left knee
        wave(0.45, 1.3, 2.0, t),                                   // front-right hip
        wave(0.5, 2.3, 1.5, t),                                    // front-right knee
        wave(0.5, 2.7, 4.0, t),                                    // back-left hip
        wave(0.55, 1.1, 3.0, t),                                   // back-left knee
        0.7 * frontLeftHip + wave(0.2, 3.1, 1.0, t),               // back-right hip: the trot partner
        wave(0.6, 3.3, 5.0, t),                                    // back-right knee
        wave(0.5, 1.5, 2.5, t),                                    // neck
        0.8 * frontLeftHip + wave(0.25, 2.9, 0.7, t),              // tail root: follows the front-left hip
        wave(0.5, 0.9, 1.2, t),                                    // tail middle
    };
}

double smoothstep(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3 - 2 * x);
}

}  // namespace

Creature makeCreature(int frames) {
    if (frames < 2) throw std::invalid_argument("makeCreature: at least 2 frames");
    const Eigen::Vector3d y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
    // Bottom face: axis 2, side 0, cells over (x, y); the back and front faces: axis 0, cells over (y, z).
    auto leg = [&](const char* name, int xCell, int yCell, double length) {
        return Limb{name, 2, 0, xCell, 3, yCell, 3, length, 0.12, 0.09, {{0.12, y}, {0.55 * length, y}}};
    };
    const std::vector<Limb> limbs = {
        leg("front-left leg", 19, 6, 1.0),
        leg("front-right leg", 19, 1, 0.9),
        leg("back-left leg", 2, 6, 1.15),
        leg("back-right leg", 2, 1, 1.05),
        Limb{"neck", 0, 1, 3, 4, 4, 3, 0.6, 0.14, 0.12, {{0.12, y}}},
        Limb{"tail", 0, 0, 3, 4, 4, 3, 1.6, 0.11, 0.04, {{0.15, z}, {0.85, y}}},
    };

    Builder builder;
    builder.buildBody();
    std::vector<Eigen::Vector3d> roots;
    std::vector<Eigen::Vector3d> normals;
    Creature creature;
    creature.partNames.push_back("body");
    for (size_t l = 0; l < limbs.size(); ++l) {
        // Rebuild the lattice quad index for this limb's face (extrusion invalidates it).
        builder.bodyQuad.clear();
        for (size_t q = 0; q < builder.quads.size(); ++q) {
            const Quad& quad = builder.quads[q];
            bool body = true;
            for (int v : quad) body = body && builder.part[static_cast<size_t>(v)] == 0;
            if (!body) continue;
            // Recover (axis, side, ib, ic) of a body quad from its corner lattice coordinates.
            Eigen::Vector3d lo = builder.vertices[static_cast<size_t>(quad[0])], hi = lo;
            for (int v : quad) {
                lo = lo.cwiseMin(builder.vertices[static_cast<size_t>(v)]);
                hi = hi.cwiseMax(builder.vertices[static_cast<size_t>(v)]);
            }
            for (int a = 0; a < 3; ++a) {
                if (hi(a) - lo(a) > 1e-9) continue;
                const int b = (a + 1) % 3, c = (a + 2) % 3;
                const int side = lo(a) > 0 ? 1 : 0;
                const int ib = static_cast<int>(std::lround(lo(b) / kCell + kCells[b] / 2.0));
                const int ic = static_cast<int>(std::lround(lo(c) / kCell + kCells[c] / 2.0));
                builder.bodyQuad[{a, side, ib, ic}] = q;
            }
        }
        roots.push_back(builder.extrude(limbs[l], static_cast<int>(l) + 1));
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        n(limbs[l].faceAxis) = limbs[l].faceSide == 1 ? 1.0 : -1.0;
        normals.push_back(n);
        creature.partNames.push_back(limbs[l].name);
        creature.jointCount += static_cast<int>(limbs[l].joints.size());
    }

    const int V = static_cast<int>(builder.vertices.size());
    Positions rest(V, 3);
    for (int v = 0; v < V; ++v) rest.row(v) = builder.vertices[static_cast<size_t>(v)].transpose();
    Triangles faces(2 * static_cast<int>(builder.quads.size()), 3);
    for (size_t q = 0; q < builder.quads.size(); ++q) {
        const Quad& quad = builder.quads[q];
        faces.row(static_cast<int>(2 * q)) << quad[0], quad[1], quad[2];
        faces.row(static_cast<int>(2 * q + 1)) << quad[0], quad[2], quad[3];
    }

    creature.part = builder.part;
    creature.sequence.faces = faces;
    for (int f = 0; f < frames; ++f) {
        const double t = static_cast<double>(f) / (frames - 1);
        const std::vector<double> angles = jointAngles(t);
        Positions x = rest;
        for (int v = 0; v < V; ++v) {
            const int p = builder.part[static_cast<size_t>(v)];
            if (p == 0) continue;
            const Limb& limb = limbs[static_cast<size_t>(p - 1)];
            const Eigen::Vector3d root = roots[static_cast<size_t>(p - 1)], n = normals[static_cast<size_t>(p - 1)];
            int firstJoint = 0;
            for (int l = 0; l < p - 1; ++l) firstJoint += static_cast<int>(limbs[static_cast<size_t>(l)].joints.size());
            Eigen::Vector3d position = rest.row(v).transpose();
            const double s = (position - root).dot(n);
            // Distal joint first, in the rest frame; each proximal one then carries it along.
            for (int j = static_cast<int>(limb.joints.size()) - 1; j >= 0; --j) {
                const Joint& joint = limb.joints[static_cast<size_t>(j)];
                const double share = smoothstep((s - joint.at + kBlendHalfWidth) / (2 * kBlendHalfWidth));
                if (share == 0) continue;
                const Eigen::Vector3d pivot = root + joint.at * n;
                const Eigen::AngleAxisd rotation(share * angles[static_cast<size_t>(firstJoint + j)], joint.axis);
                position = pivot + rotation * (position - pivot);
            }
            x.row(v) = position.transpose();
        }
        // The whole creature walks forward and bobs.
        const Eigen::RowVector3d translation(0.6 * t, 0.0, 0.03 * std::sin(2 * M_PI * 4 * t));
        x.rowwise() += translation;
        creature.sequence.frames.push_back(std::move(x));
        creature.sequence.frameNames.push_back("creature frame " + std::to_string(f));
    }
    return creature;
}

void writeCreature(const Creature& creature, const std::string& folder) {
    std::filesystem::create_directories(folder);
    const MeshSequence& s = creature.sequence;
    for (int f = 0; f < s.frameCount(); ++f)
        writeObj(folder + "/" + numberedObjName("frame", f, s.frameCount()), s.frames[static_cast<size_t>(f)], s.faces,
                 "planted creature, frame " + std::to_string(f));
    std::ostringstream parts;
    parts << "# part index per vertex:";
    for (int p = 0; p < creature.partCount(); ++p) parts << ' ' << p << '=' << creature.partNames[static_cast<size_t>(p)];
    parts << '\n';
    for (int p : creature.part) parts << p << '\n';
    writeFileAtomically(folder + "/parts.txt", parts.str());
}

}  // namespace sdg::test
