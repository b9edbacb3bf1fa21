// `proppant export-foam CASE DIR`: the case's boxes, patches and fluid as an OpenFOAM v1912
// simpleFoam case (coupling/io/foam_case.hpp), the FV referee of docs/fv-crosscheck.md.
#include <CLI/CLI.hpp>
#include <iostream>

#include "coupling/app/case_loader.hpp"
#include "coupling/app/commands.hpp"
#include "coupling/app/errors.hpp"
#include "coupling/io/foam_case.hpp"

namespace proppant::app {

void add_export_foam_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("export-foam", "Write an OpenFOAM (v1912, simpleFoam laminar) case of a box geometry");
  struct Opts {
    std::string file, dir, empty, symmetry;
    std::vector<std::string> sets;
    io::FoamCaseOptions o;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("case", o->file, "Case file (TOML) with [[geometry.box]] entries")->required();
  cmd->add_option("dir", o->dir, "Directory of the OpenFOAM case (created)")->required();
  cmd->add_option("--set", o->sets, "Override a case key (repeatable)")->allow_extra_args(false);
  cmd->add_option("--cells-across", o->o.mesh.cells_across, "Cells across the aperture (thinnest box extent)")->capture_default_str();
  cmd->add_option("--in-plane-cell", o->o.mesh.in_plane_cell,
                  "Cell size (m) along intervals longer than the aperture; default: the aperture cell (cubic cells)");
  cmd->add_option("--empty-axis", o->empty, "x, y or z: one cell with 'empty' faces along this axis (2-D problem)");
  cmd->add_option("--symmetry", o->symmetry,
                  "Axes (e.g. y,z) cut at the middle of the geometry, low half kept, the cut a symmetryPlane "
                  "(only for a scene symmetric about it; compare then needs --mirror)");
  cmd->add_option("--iterations", o->o.iterations, "simpleFoam iterations at most")->capture_default_str();
  cmd->add_option("--residual-p", o->o.residual_p, "Stop when p's initial residual is below this (and U's)")->capture_default_str();
  cmd->add_option("--residual-U", o->o.residual_U, "Stop when U's initial residual is below this (and p's)")->capture_default_str();
  cmd->add_option("--write-interval", o->o.write_interval, "Iterations between writes (0: at the end)");
  cmd->footer("Inlets: fixedValue plug at the case's velocity, or the developed power-law profile\n"
              "(fixedProfile) if the inlet says profile = \"power_law\". Outlets: fixed kinematic pressure\n"
              "p/rho. Walls: noSlip. Then: blockMesh -case DIR && simpleFoam -case DIR && foamToVTK -case DIR -latestTime\n"
              "Example:\n  proppant export-foam cases/case2_t.toml runs/foam_t8 --cells-across 8");
  cmd->callback([o] {
    Scene s = load_scene(o->file, o->sets);
    if (!o->empty.empty()) {
      if (o->empty.size() != 1 || o->empty[0] < 'x' || o->empty[0] > 'z')
        throw InputError("--empty-axis: expected x, y or z, got '" + o->empty + "'");
      o->o.mesh.empty_axis = o->empty[0] - 'x';
    }
    for (std::size_t i = 0; i < o->symmetry.size(); ++i) {
      const char c = o->symmetry[i];
      if (c == ',') continue;
      if (c < 'x' || c > 'z') throw InputError("--symmetry: expected axes x, y, z separated by commas, got '" + o->symmetry + "'");
      o->o.mesh.symmetry[c - 'x'] = true;
    }
    if (o->o.iterations < 1) throw InputError("--iterations: expected >= 1");
    io::FoamBlockMesh m;
    try {
      m = io::write_foam_case(s, o->dir, o->o);
    } catch (const io::FoamCaseError& e) {
      throw InputError(o->file + ": export-foam: " + e.what());
    }
    std::cout << "wrote OpenFOAM case " << o->dir << ": " << m.blocks.size() << " blocks, " << m.cells()
              << " cells, aperture " << m.aperture << " m at " << o->o.mesh.cells_across << " cells, in-plane-cell "
              << (o->o.mesh.in_plane_cell > 0 ? o->o.mesh.in_plane_cell : m.aperture / o->o.mesh.cells_across) << " m\n";
    for (int a = 0; a < 3; ++a)
      if (o->o.mesh.symmetry[a])
        std::cout << "  symmetry plane " << char('x' + a) << " = " << m.symmetry_plane[a]
                  << " m (compare with --mirror " << char('x' + a) << "=" << m.symmetry_plane[a] << ")\n";
    for (const auto& p : m.patches)
      if (!p.faces.empty()) std::cout << "  patch " << p.name << " (" << p.type << "): " << p.cells_faces << " faces, " << p.area << " m^2\n";
  });
}

}  // namespace proppant::app
