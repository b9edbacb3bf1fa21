#include "coupling/io/foam_case.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "coupling/dimensionless.hpp"
#include "coupling/fluid_run.hpp"
#include "coupling/format.hpp"
#include "coupling/vtk_io.hpp"

namespace proppant::io {

namespace fs = std::filesystem;

namespace {


// Sorted distinct box bounds along one axis (bounds closer than 1e-9 of the extent are one).
std::vector<double> cuts(const std::vector<geom::Box>& boxes, int a) {
  std::vector<double> c;
  for (const auto& b : boxes) c.push_back(b.lo[a]), c.push_back(b.hi[a]);
  std::sort(c.begin(), c.end());
  const double tol = 1e-9 * std::max(1.0, std::abs(c.back() - c.front()));
  std::vector<double> u;
  for (double x : c)
    if (u.empty() || x - u.back() > tol) u.push_back(x);
  return u;
}

bool contains(const geom::Box& b, const std::array<double, 3>& p) {
  for (int a = 0; a < 3; ++a)
    if (!(p[a] > b.lo[a] && p[a] < b.hi[a])) return false;
  return true;
}

const std::string kHeader =
    "/*--------------------------------*- C++ -*----------------------------------*\\\n"
    "  Written by proppant export-foam (OpenFOAM v1912). Regenerate rather than edit.\n"
    "\\*---------------------------------------------------------------------------*/\n";

std::string foam_file(const std::string& cls, const std::string& location, const std::string& object) {
  return kHeader + "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       " + cls +
         ";\n    location    \"" + location + "\";\n    object      " + object + ";\n}\n\n";
}

std::string vec(const std::array<double, 3>& v) { return "(" + num(v[0], 10) + " " + num(v[1], 10) + " " + num(v[2], 10) + ")"; }

}  // namespace

long long FoamBlockMesh::cells() const {
  long long c = 0;
  for (const auto& b : blocks) c += 1LL * b.cells[0] * b.cells[1] * b.cells[2];
  return c;
}

namespace {

void check_mesh_options(const std::vector<geom::Box>& boxes, const FoamMeshOptions& opt) {
  if (boxes.empty()) throw FoamCaseError("the case has no [[geometry.box]] entries (a voxel-file geometry cannot be exported: blockMesh needs boxes)");
  if (opt.cells_across < 1 || opt.cells_across > 1000)
    throw FoamCaseError("--cells-across must be between 1 and 1000, got " + std::to_string(opt.cells_across));
  if (opt.in_plane_cell < 0) throw FoamCaseError("--in-plane-cell must be >= 0 m");
  if (opt.empty_axis < -1 || opt.empty_axis > 2) throw FoamCaseError("empty axis must be x, y or z");
}

// The block grid: the box bounds along each axis (cut at the middle and the low half kept on a
// symmetry axis) and the cells of each interval, shared by every block on it so the blocks
// conform: aperture / cells_across along intervals no longer than the aperture, in_plane_cell
// along longer ones, one along the empty axis.
struct BlockGrid {
  std::array<std::vector<double>, 3> c;
  std::array<std::vector<int>, 3> count;
  int n(int a) const { return int(c[a].size()) - 1; }
  std::array<double, 3> centre(int i, int j, int k) const {
    return {0.5 * (c[0][i] + c[0][i + 1]), 0.5 * (c[1][j] + c[1][j + 1]), 0.5 * (c[2][k] + c[2][k + 1])};
  }
};

BlockGrid block_grid(const std::vector<geom::Box>& boxes, const FoamMeshOptions& opt, FoamBlockMesh& m) {
  const double h = m.aperture / opt.cells_across;
  const double h_long = opt.in_plane_cell > 0 ? opt.in_plane_cell : h;
  BlockGrid bg;
  auto& c = bg.c;
  for (int a = 0; a < 3; ++a) {
    c[a] = cuts(boxes, a);
    if (opt.symmetry[a]) {
      if (a == opt.empty_axis) throw FoamCaseError("a symmetry axis cannot also be the empty axis");
      const double mid = 0.5 * (c[a].front() + c[a].back());
      m.symmetry_plane[a] = mid;
      std::vector<double> low;
      for (double x : c[a])
        if (x < mid - 1e-9 * (c[a].back() - c[a].front())) low.push_back(x);
      low.push_back(mid);
      c[a] = low;
    }
    if (a == opt.empty_axis && c[a].size() != 2)
      throw FoamCaseError(std::string("a 2-D export needs every box to span the same range along ") + char('x' + a));
    for (std::size_t i = 0; i + 1 < c[a].size(); ++i) {
      const double len = c[a][i + 1] - c[a][i];
      const double cell = len <= m.aperture * (1 + 1e-9) ? h : h_long;
      bg.count[a].push_back(a == opt.empty_axis ? 1 : std::max(1, int(std::lround(len / cell))));
    }
  }
  return bg;
}

// The mesh's patches: the scene's inlets and outlets in scene order, then "walls",
// "frontAndBack" (2-D) and one planar patch per symmetry cut (a symmetryPlane must be flat).
std::vector<FoamPatchFaces> patch_slots(const std::vector<geom::Patch>& patches, const FoamMeshOptions& opt) {
  const std::size_t np = patches.size();
  std::vector<FoamPatchFaces> v(np + 5);
  for (std::size_t p = 0; p < np; ++p) {
    v[p].name = patches[p].name;
    v[p].type = "patch";
    if (patches[p].axis == opt.empty_axis)
      throw FoamCaseError((patches[p].inlet ? "inlet '" : "outlet '") + patches[p].name +
                          "' lies on a face of the 2-D export's empty axis");
  }
  v[np].name = "walls";
  v[np].type = "wall";
  v[np + 1].name = "frontAndBack", v[np + 1].type = "empty";
  for (int a = 0; a < 3; ++a) v[np + 2 + a].name = std::string("symmetry_") + char('x' + a), v[np + 2 + a].type = "symmetryPlane";
  return v;
}

// The patch slot of a block's boundary face (axis a, side -1/+1, at `plane`): the empty axis's
// frontAndBack, the far face of a symmetry axis, an inlet or outlet on its box's face whose box
// holds the block, else walls.
std::size_t face_patch(const std::vector<geom::Box>& boxes, const std::vector<geom::Patch>& patches, const FoamMeshOptions& opt,
                       const BlockGrid& bg, int a, int side, int idx_a, double plane, const std::array<double, 3>& centre) {
  const std::size_t np = patches.size();
  std::size_t target = a == opt.empty_axis ? np + 1 : np;
  if (opt.symmetry[a] && side > 0 && idx_a + 1 == bg.n(a)) target = np + 2 + a;
  for (std::size_t p = 0; p < np && target == np; ++p) {
    const auto& pa = patches[p];
    if (pa.axis != a || pa.side != side) continue;
    const auto bx = std::find_if(boxes.begin(), boxes.end(), [&](const geom::Box& x) { return x.name == pa.box; });
    if (bx == boxes.end()) throw FoamCaseError("patch '" + pa.name + "' names box '" + pa.box + "', which does not exist");
    const double face = side < 0 ? bx->lo[a] : bx->hi[a];
    if (std::abs(face - plane) > 1e-9 * std::max(1.0, std::abs(plane)) || !contains(*bx, centre)) continue;
    target = p;
  }
  return target;
}

// Every scene patch must have a face (without a symmetry cut), and an inlet must be left.
void check_patch_faces(const FoamBlockMesh& m, const std::vector<geom::Patch>& patches, const FoamMeshOptions& opt) {
  const std::size_t np = patches.size();
  for (std::size_t p = 0; p < np; ++p)
    if (m.patches[p].faces.empty() && !opt.symmetry[0] && !opt.symmetry[1] && !opt.symmetry[2])
      throw FoamCaseError((patches[p].inlet ? "inlet '" : "outlet '") + patches[p].name + "' (box '" + patches[p].box +
                          "', face " + geom::face_name(patches[p].axis, patches[p].side) +
                          ") has no boundary face: that face is inside another box");
  bool inlet_left = false;
  for (std::size_t p = 0; p < np; ++p) inlet_left |= patches[p].inlet && !m.patches[p].faces.empty();
  if (!inlet_left) throw FoamCaseError("no inlet face is left in the kept half of the symmetry cut");
}

}  // namespace

FoamBlockMesh foam_block_mesh(const std::vector<geom::Box>& boxes, const std::vector<geom::Patch>& patches,
                              const FoamMeshOptions& opt) {
  check_mesh_options(boxes, opt);
  FoamBlockMesh m;
  m.aperture = 1e300;
  for (const auto& b : boxes)
    for (int a = 0; a < 3; ++a)
      if (a != opt.empty_axis) m.aperture = std::min(m.aperture, b.hi[a] - b.lo[a]);
  const BlockGrid bg = block_grid(boxes, opt, m);
  const auto& c = bg.c;
  const int I = bg.n(0), J = bg.n(1), K = bg.n(2);
  auto fluid = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= I || j >= J || k >= K) return false;
    const auto p = bg.centre(i, j, k);
    for (const auto& b : boxes)
      if (contains(b, p)) return true;
    return false;
  };
  std::map<std::array<int, 3>, int> vid;
  auto vertex = [&](int i, int j, int k) {
    auto [it, fresh] = vid.try_emplace({i, j, k}, int(m.vertices.size()));
    if (fresh) m.vertices.push_back({c[0][i], c[1][j], c[2][k]});
    return it->second;
  };
  m.patches = patch_slots(patches, opt);
  // Hex vertex order and its outward faces (OpenFOAM's hex cell model).
  static constexpr int kFaces[6][4] = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};
  for (int k = 0; k < K; ++k)
    for (int j = 0; j < J; ++j)
      for (int i = 0; i < I; ++i) {
        if (!fluid(i, j, k)) continue;
        FoamBlockMesh::Block b;
        b.v = {vertex(i, j, k), vertex(i + 1, j, k), vertex(i + 1, j + 1, k), vertex(i, j + 1, k),
               vertex(i, j, k + 1), vertex(i + 1, j, k + 1), vertex(i + 1, j + 1, k + 1), vertex(i, j + 1, k + 1)};
        b.cells = {bg.count[0][i], bg.count[1][j], bg.count[2][k]};
        const int idx[3] = {i, j, k};
        const std::array<double, 3> centre = bg.centre(i, j, k);
        for (int f = 0; f < 6; ++f) {
          const int a = f / 2, side = f % 2 ? 1 : -1;
          int nb[3] = {i, j, k};
          nb[a] += side;
          if (fluid(nb[0], nb[1], nb[2])) continue;
          const double plane = c[a][idx[a] + (side > 0 ? 1 : 0)];
          auto& P = m.patches[face_patch(boxes, patches, opt, bg, a, side, idx[a], plane, centre)];
          P.faces.push_back({b.v[kFaces[f][0]], b.v[kFaces[f][1]], b.v[kFaces[f][2]], b.v[kFaces[f][3]]});
          const int t1 = (a + 1) % 3, t2 = (a + 2) % 3;
          P.cells_faces += 1LL * b.cells[t1] * b.cells[t2];
          P.area += (c[t1][idx[t1] + 1] - c[t1][idx[t1]]) * (c[t2][idx[t2] + 1] - c[t2][idx[t2]]);
        }
        m.blocks.push_back(b);
      }
  check_patch_faces(m, patches, opt);
  return m;
}

std::string block_mesh_dict(const FoamBlockMesh& m) {
  std::ostringstream o;
  o << foam_file("dictionary", "system", "blockMeshDict");
  o << "// " << m.blocks.size() << " blocks, " << m.cells() << " cells; aperture " << num(m.aperture, 10) << " m\n";
  o << "scale 1;\n\nvertices\n(\n";
  for (std::size_t v = 0; v < m.vertices.size(); ++v) o << "    " << vec(m.vertices[v]) << "  // " << v << "\n";
  o << ");\n\nblocks\n(\n";
  for (const auto& b : m.blocks) {
    o << "    hex (";
    for (int i = 0; i < 8; ++i) o << b.v[i] << (i < 7 ? " " : "");
    o << ") (" << b.cells[0] << " " << b.cells[1] << " " << b.cells[2] << ") simpleGrading (1 1 1)\n";
  }
  o << ");\n\nedges\n(\n);\n\nboundary\n(\n";
  for (const auto& p : m.patches) {
    if (p.faces.empty()) continue;
    o << "    " << p.name << "\n    {\n        type " << p.type << ";\n        faces\n        (\n";
    for (const auto& f : p.faces) o << "            (" << f[0] << " " << f[1] << " " << f[2] << " " << f[3] << ")\n";
    o << "        );\n    }\n";
  }
  o << ");\n\nmergePatchPairs\n(\n);\n";
  return o.str();
}

namespace {

// system/controlDict: simpleFoam to opt.iterations, and the flow rate and mean kinematic pressure
// on every inlet and outlet patch every 10 iterations, so the pressure drop and the outflow split
// read off postProcessing/ without sampling.
std::string control_dict(const Scene& s, const FoamBlockMesh& m, const FoamCaseOptions& opt) {
  std::ostringstream cd;
  const int write_every = opt.write_interval > 0 ? opt.write_interval : opt.iterations;
  cd << foam_file("dictionary", "system", "controlDict")
     << "application     simpleFoam;\nstartFrom       latestTime;\nstartTime       0;\nstopAt          endTime;\n"
     << "endTime         " << opt.iterations << ";\ndeltaT          1;\nwriteControl    timeStep;\nwriteInterval   "
     << write_every << ";\npurgeWrite      2;\nwriteFormat     binary;\nwritePrecision  10;\nwriteCompression off;\n"
     << "timeFormat      general;\ntimePrecision   8;\nrunTimeModifiable false;\n\nfunctions\n{\n"
     << "    residuals\n    {\n        type            solverInfo;\n        libs            (\"libutilityFunctionObjects.so\");\n"
     << "        fields          (U p);\n        writeResidualFields no;\n    }\n";
  for (std::size_t q = 0; q < s.patches.size(); ++q) {
    const auto& p = s.patches[q];
    if (m.patches[q].faces.empty()) continue;
    cd << "    flow_" << p.name << "\n    {\n        type            surfaceFieldValue;\n"
       << "        libs            (\"libfieldFunctionObjects.so\");\n        writeControl    timeStep;\n        writeInterval   10;\n"
       << "        log             false;\n        writeFields     false;\n        regionType      patch;\n        name            " << p.name
       << ";\n        operation       sum;\n        fields          (phi);\n    }\n";
    cd << "    pressure_" << p.name << "\n    {\n        type            surfaceFieldValue;\n"
       << "        libs            (\"libfieldFunctionObjects.so\");\n        writeControl    timeStep;\n        writeInterval   10;\n"
       << "        log             false;\n        writeFields     false;\n        regionType      patch;\n        name            " << p.name
       << ";\n        operation       areaAverage;\n        fields          (p);\n    }\n";
  }
  cd << "}\n";
  return cd.str();
}

// system/fvSchemes: second order, steady.
std::string fv_schemes() {
  return foam_file("dictionary", "system", "fvSchemes") +
         "ddtSchemes\n{\n    default         steadyState;\n}\n\n"
         "gradSchemes\n{\n    default         Gauss linear;\n}\n\n"
         "divSchemes\n{\n    default         none;\n    div(phi,U)      bounded Gauss linearUpwind grad(U);\n"
         "    div((nuEff*dev2(T(grad(U))))) Gauss linear;\n}\n\n"
         "laplacianSchemes\n{\n    default         Gauss linear corrected;\n}\n\n"
         "interpolationSchemes\n{\n    default         linear;\n}\n\n"
         "snGradSchemes\n{\n    default         corrected;\n}\n";
}

// system/fvSolution: SIMPLEC with GAMG for p, stopped by the residual targets.
std::string fv_solution(const FoamCaseOptions& opt) {
  std::ostringstream sol;
  sol << foam_file("dictionary", "system", "fvSolution")
      << "solvers\n{\n    p\n    {\n        solver          GAMG;\n        smoother        GaussSeidel;\n"
      << "        tolerance       1e-10;\n        relTol          0.05;\n    }\n\n"
      << "    U\n    {\n        solver          smoothSolver;\n        smoother        symGaussSeidel;\n"
      << "        tolerance       1e-12;\n        relTol          0.1;\n    }\n}\n\n"
      << "SIMPLE\n{\n    nNonOrthogonalCorrectors 0;\n    consistent      yes;\n    residualControl\n    {\n"
      << "        p               " << num(opt.residual_p, 10) << ";\n        U               " << num(opt.residual_U, 10) << ";\n    }\n}\n\n"
      << "relaxationFactors\n{\n    equations\n    {\n        U               0.9;\n    }\n}\n";
  return sol.str();
}

// constant/transportProperties. OpenFOAM's incompressible viscosity is kinematic:
// nu = (k / rho) gamma^(n-1), clamped to [mu_min, mu_max] / rho (docs/physics.md section 2.5, the
// same law and clamp as the LBM).
std::string transport_properties(const Scene& s) {
  const double rho = s.fluid.density;
  std::ostringstream tp;
  tp << foam_file("dictionary", "constant", "transportProperties");
  if (s.fluid.power_law && s.fluid.flow_index != 1.0) {
    tp << "// power law k = " << num(s.fluid.consistency, 10) << " Pa s^n, n = " << num(s.fluid.flow_index, 10) << ", clamp ["
       << num(s.fluid.mu_min, 10) << ", " << num(s.fluid.mu_max, 10) << "] Pa s, density " << num(rho, 10) << " kg/m^3\n"
       << "transportModel  powerLaw;\n\npowerLawCoeffs\n{\n"
       << "    k               [0 2 -1 0 0 0 0] " << num(s.fluid.consistency / rho, 10) << ";\n"
       << "    n               [0 0 0 0 0 0 0] " << num(s.fluid.flow_index, 10) << ";\n"
       << "    nuMin           [0 2 -1 0 0 0 0] " << num(s.fluid.mu_min / rho, 10) << ";\n"
       << "    nuMax           [0 2 -1 0 0 0 0] " << num(s.fluid.mu_max / rho, 10) << ";\n}\n";
  } else {
    const double mu = s.fluid.power_law ? std::clamp(s.fluid.consistency, s.fluid.mu_min, s.fluid.mu_max) : s.fluid.viscosity;
    tp << "// Newtonian, mu = " << num(mu, 10) << " Pa s, density " << num(rho, 10) << " kg/m^3\n"
       << "transportModel  Newtonian;\n\nnu              [0 2 -1 0 0 0 0] " << num(mu / rho, 10) << ";\n";
  }
  return tp.str();
}

// The 0/U entry of an inlet: a plug at the case's mean velocity, or the developed power-law
// profile across the patch's thin transverse extent, plug along the other (as
// coupling/fluid_run.cpp), tabulated at the face centres of this mesh and scaled so that the
// face-area mean is the case's velocity.
void inlet_velocity(std::ostream& U, const Scene& s, const geom::Patch& pa, const InletSpec& in, const FoamBlockMesh& m,
                    const FoamCaseOptions& opt) {
  const double n_pl = s.fluid.power_law ? s.fluid.flow_index : 1.0;
  std::array<double, 3> w{0, 0, 0};
  w[pa.axis] = -pa.side * in.velocity;  // into the domain
  if (in.profile == "plug") {
    U << "        // plug at the case's mean velocity " << num(in.velocity, 10) << " m/s (the LBM's inlet at ramp end)\n"
      << "        type            fixedValue;\n        value           uniform " << vec(w) << ";\n";
    return;
  }
  const auto bx = *std::find_if(s.boxes.begin(), s.boxes.end(), [&](const geom::Box& b) { return b.name == pa.box; });
  int t1 = (pa.axis + 1) % 3, t2 = (pa.axis + 2) % 3;
  if (t1 == opt.mesh.empty_axis) std::swap(t1, t2);
  const int thin = t2 == opt.mesh.empty_axis ? t1 : (bx.hi[t1] - bx.lo[t1] <= bx.hi[t2] - bx.lo[t2] ? t1 : t2);
  const double e = bx.hi[thin] - bx.lo[thin];
  const int nf = std::max(1, int(std::lround(e / (m.aperture / opt.mesh.cells_across))));
  double mean = 0;
  for (int f = 0; f < nf; ++f) mean += power_law_profile_shape((f + 0.5) / nf - 0.5, n_pl) / nf;
  std::array<double, 3> dir{0, 0, 0};
  dir[thin] = 1;
  U << "        // developed power-law profile across " << char('x' + thin) << " (n = " << num(n_pl, 10)
    << "), face-mean " << num(in.velocity, 10) << " m/s\n"
    << "        type            fixedProfile;\n        direction       " << vec(dir) << ";\n        origin          "
    << num(bx.lo[thin], 10) << ";\n        profile         table\n        (\n";
  auto row = [&](double sv, double shape) {
    std::array<double, 3> v = w;
    v[pa.axis] *= shape / mean;
    U << "            (" << num(sv, 10) << " " << vec(v) << ")\n";
  };
  row(0, 0);
  for (int f = 0; f < nf; ++f) row((f + 0.5) / nf * e, power_law_profile_shape((f + 0.5) / nf - 0.5, n_pl));
  row(e, 0);
  U << "        );\n        value           uniform " << vec(w) << ";\n";
}

// 0/U and 0/p: inlets (velocity, zero-gradient pressure), outlets (zero-gradient velocity, the
// case's gauge pressure / rho), walls, the empty faces and the symmetry planes.
std::pair<std::string, std::string> initial_fields(const Scene& s, const FoamBlockMesh& m, const FoamCaseOptions& opt) {
  const double rho = s.fluid.density;
  std::ostringstream U, p;
  U << foam_file("volVectorField", "0", "U") << "dimensions      [0 1 -1 0 0 0 0];\n\ninternalField   uniform (0 0 0);\n\nboundaryField\n{\n";
  p << foam_file("volScalarField", "0", "p") << "// kinematic pressure p / rho (m^2/s^2)\n"
    << "dimensions      [0 2 -2 0 0 0 0];\n\ninternalField   uniform 0;\n\nboundaryField\n{\n";
  std::size_t in_k = 0, out_k = 0;
  for (std::size_t q = 0; q < s.patches.size(); ++q) {
    const auto& pa = s.patches[q];
    if (m.patches[q].faces.empty()) {  // in the half a symmetry plane dropped
      (pa.inlet ? in_k : out_k)++;
      continue;
    }
    U << "    " << pa.name << "\n    {\n";
    p << "    " << pa.name << "\n    {\n";
    if (pa.inlet) {
      inlet_velocity(U, s, pa, s.inlets.at(in_k++), m, opt);
      p << "        type            zeroGradient;\n";
    } else {
      const auto& out = s.outlets.at(out_k++);
      U << "        type            zeroGradient;\n";
      p << "        type            fixedValue;\n        value           uniform " << num(out.pressure / rho, 10)
        << ";  // " << num(out.pressure, 10) << " Pa gauge / " << num(rho, 10) << " kg/m^3\n";
    }
    U << "    }\n";
    p << "    }\n";
  }
  U << "    walls\n    {\n        type            noSlip;\n    }\n";
  p << "    walls\n    {\n        type            zeroGradient;\n    }\n";
  if (opt.mesh.empty_axis >= 0) {
    U << "    frontAndBack\n    {\n        type            empty;\n    }\n";
    p << "    frontAndBack\n    {\n        type            empty;\n    }\n";
  }
  for (int a = 0; a < 3; ++a)
    if (!m.patches[s.patches.size() + 2 + a].faces.empty()) {
      const std::string n = m.patches[s.patches.size() + 2 + a].name;
      U << "    " << n << "\n    {\n        type            symmetryPlane;\n    }\n";
      p << "    " << n << "\n    {\n        type            symmetryPlane;\n    }\n";
    }
  U << "}\n";
  p << "}\n";
  return {U.str(), p.str()};
}

}  // namespace

FoamBlockMesh write_foam_case(const Scene& s, const std::string& dir, const FoamCaseOptions& opt) {
  if (s.boxes.empty() || s.patches.empty())
    throw FoamCaseError(s.file + ": export-foam needs a box geometry with box-face inlets/outlets; this case reads a voxel file");
  for (const auto& in : s.inlets)
    if (in.velocity <= 0) throw FoamCaseError(s.file + ": inlet '" + in.name + "' has velocity <= 0");
  const FoamBlockMesh m = foam_block_mesh(s.boxes, s.patches, opt.mesh);
  fs::create_directories(fs::path(dir) / "system");
  fs::create_directories(fs::path(dir) / "constant");
  fs::create_directories(fs::path(dir) / "0");
  auto put = [&](const std::string& rel, const std::string& text) { write_text_atomic((fs::path(dir) / rel).string(), text); };
  put("system/blockMeshDict", block_mesh_dict(m));
  put("system/controlDict", control_dict(s, m, opt));
  put("system/fvSchemes", fv_schemes());
  put("system/fvSolution", fv_solution(opt));
  put("constant/transportProperties", transport_properties(s));
  put("constant/turbulenceProperties", foam_file("dictionary", "constant", "turbulenceProperties") + "simulationType  laminar;\n");
  const auto [U, p] = initial_fields(s, m, opt);
  put("0/U", U);
  put("0/p", p);
  return m;
}

}  // namespace proppant::io
