#include "support.h"

#include "sparsedg/geometry/cotangent_laplacian.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/io/splocs_files.h"
#include "sparsedg/io/make_sequence.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace sdg::test {

std::string dataPath(const std::string& relative) { return std::string(SPARSEDG_SOURCE_DIR) + "/data/" + relative; }
std::string sourcePath(const std::string& relative) { return std::string(SPARSEDG_SOURCE_DIR) + "/" + relative; }

const MeshSequence& dataSequence(const std::string& name) {
    static std::map<std::string, MeshSequence> loaded;
    auto it = loaded.find(name);
    if (it == loaded.end()) it = loaded.emplace(name, loadSplocsAnimation(dataPath(name + "/" + name + ".h5"))).first;
    return it->second;
}

TriangleMesh dataFrame(const std::string& name, int frame) {
    const MeshSequence& s = dataSequence(name);
    return {s.frames.at(static_cast<size_t>(frame)), s.faces};
}

TempDir::TempDir() {
    static std::mt19937_64 rng(std::random_device{}());
    for (int attempt = 0; attempt < 100; ++attempt) {
        fs::path p = fs::temp_directory_path() / ("sparsedg-test-" + std::to_string(rng()));
        if (fs::create_directory(p)) {
            path_ = p.string();
            return;
        }
    }
    throw std::runtime_error("cannot create a temporary folder");
}

TempDir::~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path);
}

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

TriangleMesh icosphere(int subdivisions) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                      {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                         {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                         {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                         {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (auto& p : v) p.normalize();
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<int, int>, int> midpoint;
        auto mid = [&](int a, int b) {
            auto key = std::minmax(a, b);
            auto it = midpoint.find(key);
            if (it != midpoint.end()) return it->second;
            v.push_back((v[a] + v[b]).normalized());
            midpoint[key] = static_cast<int>(v.size()) - 1;
            return static_cast<int>(v.size()) - 1;
        };
        std::vector<std::array<int, 3>> next;
        for (auto& tri : f) {
            int a = mid(tri[0], tri[1]), b = mid(tri[1], tri[2]), c = mid(tri[2], tri[0]);
            next.push_back({tri[0], a, c});
            next.push_back({tri[1], b, a});
            next.push_back({tri[2], c, b});
            next.push_back({a, b, c});
        }
        f = std::move(next);
    }
    TriangleMesh mesh;
    mesh.vertices.resize(static_cast<int>(v.size()), 3);
    for (size_t i = 0; i < v.size(); ++i) mesh.vertices.row(static_cast<int>(i)) = v[i].transpose();
    mesh.faces.resize(static_cast<int>(f.size()), 3);
    for (size_t i = 0; i < f.size(); ++i)
        for (int k = 0; k < 3; ++k) mesh.faces(static_cast<int>(i), k) = f[i][k];
    return mesh;
}

TriangleMesh grid(double sx, double sy, int nx, int ny) {
    TriangleMesh mesh;
    mesh.vertices.resize((nx + 1) * (ny + 1), 3);
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) mesh.vertices.row(j * (nx + 1) + i) << sx * i / nx, sy * j / ny, 0.0;
    mesh.faces.resize(2 * nx * ny, 3);
    int k = 0;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
            mesh.faces.row(k++) << a, b, d;
            mesh.faces.row(k++) << a, d, c;
        }
    return mesh;
}

MeshSequence articulatedTube(int frames, int around, int rings) {
    const double radius = 0.1, length = 1.0, dz = length / (rings - 1), width = 0.08;
    const double joint1 = length / 3, joint2 = 2 * length / 3;
    Triangles faces(2 * around * (rings - 1), 3);
    int k = 0;
    for (int r = 0; r + 1 < rings; ++r)
        for (int a = 0; a < around; ++a) {
            const int v00 = r * around + a, v01 = r * around + (a + 1) % around;
            const int v10 = v00 + around, v11 = v01 + around;
            faces.row(k++) << v00, v01, v11;
            faces.row(k++) << v00, v11, v10;
        }
    // Bend angle along the tube: each joint adds its angle smoothly over +-width around it.
    auto smooth = [&](double z, double joint) {
        const double t = std::clamp((z - joint + width) / (2 * width), 0.0, 1.0);
        return t * t * (3 - 2 * t);
    };
    std::vector<Positions> out;
    std::vector<std::string> names;
    for (int f = 0; f < frames; ++f) {
        const double phase = frames > 1 ? static_cast<double>(f) / (frames - 1) : 0.0;
        const double angle1 = 1.2 * std::sin(M_PI * phase), angle2 = -0.9 * std::sin(2 * M_PI * phase);
        auto bend = [&](double z) { return angle1 * smooth(z, joint1) + angle2 * smooth(z, joint2); };
        Positions x(around * rings, 3);
        Eigen::Vector3d centre(0, 0, 0);
        for (int r = 0; r < rings; ++r) {
            const double z = r * dz;
            if (r > 0) {  // the centre line keeps its length: step along the mid-segment direction
                const double mid = bend(z - 0.5 * dz);
                centre += dz * Eigen::Vector3d(0, -std::sin(mid), std::cos(mid));
            }
            const double b = bend(z);
            const Eigen::Vector3d across(0, std::cos(b), std::sin(b));  // ring plane: x and this
            for (int a = 0; a < around; ++a) {
                const double phi = 2 * M_PI * a / around;
                x.row(r * around + a) = (centre + radius * (std::cos(phi) * Eigen::Vector3d::UnitX() + std::sin(phi) * across)).transpose();
            }
        }
        out.push_back(std::move(x));
        names.push_back("articulated tube frame " + std::to_string(f));
    }
    return makeSequence(std::move(faces), std::move(out), std::move(names));
}

void writeObjFrames(const MeshSequence& sequence, const std::string& folder) {
    fs::create_directories(folder);
    for (int f = 0; f < sequence.frameCount(); ++f) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%03d.obj", f);
        writeObj((fs::path(folder) / name).string(), sequence.frames[f], sequence.faces);
    }
}

TriangleMesh box(double sx, double sy, double sz, int nx, int ny, int nz) {
    // Vertices on the surface of the lattice, deduplicated by integer coordinates.
    std::map<std::array<int, 3>, int> index;
    std::vector<Eigen::Vector3d> v;
    std::vector<std::array<int, 3>> f;
    auto vertex = [&](int i, int j, int k) {
        std::array<int, 3> key{i, j, k};
        auto it = index.find(key);
        if (it != index.end()) return it->second;
        v.emplace_back(sx * i / nx, sy * j / ny, sz * k / nz);
        return index[key] = static_cast<int>(v.size()) - 1;
    };
    const int n[3] = {nx, ny, nz};
    // For each axis a and side s, a grid over the two other axes (b, c) with outward normal.
    for (int a = 0; a < 3; ++a) {
        int b = (a + 1) % 3, c = (a + 2) % 3;
        for (int side = 0; side < 2; ++side) {
            for (int ib = 0; ib < n[b]; ++ib)
                for (int ic = 0; ic < n[c]; ++ic) {
                    auto at = [&](int db, int dc) {
                        int p[3];
                        p[a] = side * n[a];
                        p[b] = ib + db;
                        p[c] = ic + dc;
                        return vertex(p[0], p[1], p[2]);
                    };
                    int v00 = at(0, 0), v10 = at(1, 0), v01 = at(0, 1), v11 = at(1, 1);
                    // (b, c, a) is right-handed, so b x c = +a: counter-clockwise in (b, c) faces +a.
                    if (side == 1) {
                        f.push_back({v00, v10, v11});
                        f.push_back({v00, v11, v01});
                    } else {
                        f.push_back({v00, v11, v10});
                        f.push_back({v00, v01, v11});
                    }
                }
        }
    }
    TriangleMesh mesh;
    mesh.vertices.resize(static_cast<int>(v.size()), 3);
    for (size_t i = 0; i < v.size(); ++i) mesh.vertices.row(static_cast<int>(i)) = v[i].transpose();
    mesh.faces.resize(static_cast<int>(f.size()), 3);
    for (size_t i = 0; i < f.size(); ++i)
        for (int k = 0; k < 3; ++k) mesh.faces(static_cast<int>(i), k) = f[i][k];
    return mesh;
}

const char* cliPath() { return SPARSEDG_CLI; }

int runCli(const std::string& arguments, std::string* output) {
    std::string command = std::string("\"") + cliPath() + "\" " + arguments + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) throw std::runtime_error("cannot run " + command);
    std::string text;
    std::array<char, 4096> buffer;
    size_t n;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) text.append(buffer.data(), n);
    int status = pclose(pipe);
    if (output) *output = text;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

double creaseMeasure(const Positions& field, const Positions& rest, const Triangles& faces, double reach) {
    const CotangentLaplacian l = clampedCotangentLaplacian(rest, faces);
    const double largest = field.rowwise().norm().maxCoeff();
    if (!(largest > 0)) return 0;
    // An open border's vertices are left out: there L u is the flux across the border, not a bend.
    std::map<std::pair<int, int>, int> edgeUses;
    for (Eigen::Index f = 0; f < faces.rows(); ++f)
        for (int c = 0; c < 3; ++c) ++edgeUses[std::minmax(faces(f, c), faces(f, (c + 1) % 3))];
    std::vector<char> onBorder(static_cast<size_t>(field.rows()), 0);
    for (const auto& [edge, uses] : edgeUses)
        if (uses == 1) onBorder[static_cast<size_t>(edge.first)] = onBorder[static_cast<size_t>(edge.second)] = 1;
    double sharpest = 0;
    for (Eigen::Index v = 0; v < field.rows(); ++v) {
        if (!(l.mass(v) > 0) || onBorder[static_cast<size_t>(v)]) continue;
        Eigen::RowVector3d lu = Eigen::RowVector3d::Zero();
        for (const CotangentNeighbour& n : l.neighbours[static_cast<size_t>(v)]) lu += n.weight * (field.row(v) - field.row(n.vertex));
        sharpest = std::max(sharpest, lu.norm() / l.mass(v));
    }
    return sharpest * reach * reach / largest;
}

}  // namespace sdg::test
