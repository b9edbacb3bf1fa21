#pragma once
// An OpenFOAM (v1912) case of a box scene, for the FV cross-check (docs/fv-crosscheck.md): a
// multi-block blockMeshDict built from the same boxes and inlet/outlet faces the LBM voxelizes,
// and the dictionaries of a steady laminar simpleFoam run with the scene's fluid (powerLaw with
// the same clamp, in kinematic units). The FV mesh follows the boxes exactly, not the voxels.
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "coupling/scene.hpp"

namespace proppant::io {

// What export refuses (voxel-file geometry, a patch hidden by another box, bad options).
struct FoamCaseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct FoamMeshOptions {
  int cells_across = 8;      // cells across the aperture (the thinnest box extent)
  double in_plane_cell = 0;  // m; target cell size along intervals longer than the aperture (0: aperture / cells_across)
  int empty_axis = -1;       // 0/1/2: one cell along this axis with 'empty' faces (a 2-D problem); -1: 3-D
  // Axes cut at the middle of the geometry's extent, keeping the low half, the cut a
  // symmetryPlane: for a scene symmetric about that plane (the T about z = H/2 and about the
  // primary's mid-aperture plane), a quarter of the cost. Patches wholly in the dropped half
  // are left out (their mirror images carry them).
  std::array<bool, 3> symmetry{false, false, false};
};

struct FoamPatchFaces {
  std::string name, type;  // type: "patch", "wall" or "empty"
  std::vector<std::array<int, 4>> faces;  // vertex ids, outward normal by the right-hand rule
  long long cells_faces = 0;              // mesh faces on the patch
  double area = 0;                        // m^2
};

// The box union cut along every box bound into hex blocks (a fluid block where its centre is in
// some box), with the cell count of each interval shared by every block that uses it, so the
// blocks conform.
struct FoamBlockMesh {
  std::vector<std::array<double, 3>> vertices;
  struct Block {
    std::array<int, 8> v;
    std::array<int, 3> cells;
  };
  std::vector<Block> blocks;
  std::vector<FoamPatchFaces> patches;  // scene patches in scene order, "walls", "frontAndBack" (2-D), "symmetry_x/y/z"
  std::array<double, 3> symmetry_plane{0, 0, 0};  // position of the cut on each symmetry axis
  double aperture = 0;                  // m, thinnest box extent
  long long cells() const;
};

FoamBlockMesh foam_block_mesh(const std::vector<geom::Box>& boxes, const std::vector<geom::Patch>& patches,
                              const FoamMeshOptions& opt);
std::string block_mesh_dict(const FoamBlockMesh& m);

struct FoamCaseOptions {
  FoamMeshOptions mesh;
  int iterations = 3000;          // simpleFoam iterations at most (endTime)
  double residual_p = 1e-6, residual_U = 1e-7;  // residualControl: stop when every initial residual is below
  int write_interval = 0;         // iterations between writes; 0 = only at the end
};

// Writes DIR/system/{blockMeshDict,controlDict,fvSchemes,fvSolution},
// DIR/constant/{transportProperties,turbulenceProperties}, DIR/0/{U,p}. Pressure is kinematic
// (p / rho) as OpenFOAM's incompressible solvers use it. Returns the mesh written.
FoamBlockMesh write_foam_case(const Scene& s, const std::string& dir, const FoamCaseOptions& opt);

}  // namespace proppant::io
