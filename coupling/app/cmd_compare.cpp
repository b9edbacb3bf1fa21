// `proppant compare RUN_DIR FV_RESULT`: a lattice run against a reference flow field on the same
// geometry (OpenFOAM via foamToVTK, or another run), coupling/io/fv_compare.hpp. RUN_DIR may
// also be a case file: the reference alone, sampled at that case's lattice.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "coupling/app/case_loader.hpp"
#include "coupling/app/commands.hpp"
#include "coupling/app/errors.hpp"
#include "coupling/geometry.hpp"
#include "coupling/io/fv_compare.hpp"
#include "coupling/vtk_io.hpp"

namespace proppant::app {

namespace {

namespace fs = std::filesystem;

// Outlet names from a run's monitors.csv header (outflow_m3s_<name>), in outlet order.
std::vector<std::string> names_from_monitors(const std::string& run_dir, const std::string& prefix) {
  std::ifstream f(fs::path(run_dir) / "monitors.csv");
  std::string header, col;
  std::vector<std::string> names;
  if (!f || !std::getline(f, header)) return names;
  std::stringstream ss(header);
  while (std::getline(ss, col, ','))
    if (col.rfind(prefix, 0) == 0) names.push_back(col.substr(prefix.size()));
  return names;
}

std::vector<double> parse_list(const std::string& s, const std::string& opt) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError(opt + ": expected comma-separated numbers (m), got '" + s + "'");
    }
  }
  return v;
}

// --mirror AXIS=M, each as (axis 0/1/2, plane position in m).
std::vector<std::pair<int, double>> parse_mirrors(const std::vector<std::string>& mirrors) {
  std::vector<std::pair<int, double>> v;
  for (const auto& m : mirrors) {
    std::size_t used = 0;
    double at = 0;
    bool ok = m.size() > 2 && m[0] >= 'x' && m[0] <= 'z' && m[1] == '=';
    if (ok) try { at = std::stod(m.substr(2), &used); ok = used == m.size() - 2; } catch (const std::exception&) { ok = false; }
    if (!ok) throw InputError("--mirror: expected AXIS=POSITION in m, e.g. z=0.05, got '" + m + "'");
    v.push_back({m[0] - 'x', at});
  }
  return v;
}

// The lattice of a run's fluid output `file` (its labels array); with --case, that case's
// lattice must be the same.
lbm::LabelGrid run_grid(const std::string& file, const std::optional<Scene>& scene, const std::string& case_file) {
  const auto img = io::read_vti(file);
  const io::Field* labels = nullptr;
  for (const auto& f : img.cell_fields)
    if (f.name == "labels") labels = &f;
  if (!labels) throw io::CompareError(file + ": no 'labels' cell array (not a proppant fluid output)");
  lbm::LabelGrid grid(img.n, img.dx);
  grid.origin = img.origin;
  for (std::size_t q = 0; q < grid.label.size(); ++q) grid.label[q] = lbm::Label(labels->values[q]);
  if (scene && (scene->grid.n != grid.n || std::abs(scene->grid.dx - grid.dx) > 1e-12 * grid.dx))
    throw io::CompareError("--case " + case_file + " has a " + std::to_string(scene->grid.n[0]) + "x" +
                           std::to_string(scene->grid.n[1]) + "x" + std::to_string(scene->grid.n[2]) +
                           " lattice but the run's is " + std::to_string(grid.n[0]) + "x" + std::to_string(grid.n[1]) + "x" +
                           std::to_string(grid.n[2]));
  return grid;
}

// compare.png from tools/plot_compare.py; a warning if it cannot be drawn.
void draw_plot(const std::string& out) {
  const std::string script = std::string(PROPPANT_SOURCE_DIR) + "/tools/plot_compare.py";
  // The system interpreter, where Debian's python3-matplotlib lives (as tools/demo.sh).
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string command = python + " '" + script + "' '" + out + "'";
  if (std::system((command + " >/dev/null 2>&1").c_str()) == 0) std::cout << "wrote " << out << "/compare.png\n";
  else std::cerr << "warning: could not draw the plot (needs python3-matplotlib): " << command << "\n";
}

struct CompareOpts {
  std::string run, ref, case_file, out, stations;
  std::vector<std::string> mirrors;
  std::vector<std::string> sets;
  io::FlowField::Options fv;
  double density = 0;
  bool no_plot = false;
};

void compare_command(CompareOpts& o) {
  // VTK's probe filter and cell locator run on VTK's SMP backend (TBB in Debian's VTK), and which
  // FV cell a lattice cell centre on a shared face is sampled in can follow the threads' schedule:
  // the figures moved in the 8th digit from run to run. The sequential backend makes them
  // repeatable; it has to be chosen before VTK's first SMP call.
  ::setenv("VTK_SMP_BACKEND_IN_USE", "Sequential", 1);
  const bool case_mode = fs::path(o.run).extension() == ".toml";
  std::optional<Scene> scene;
  if (case_mode) scene = load_scene(o.run, o.sets);
  else if (!o.case_file.empty()) scene = load_scene(o.case_file, o.sets);
  if (o.density > 0) o.fv.density = o.density;
  else if (scene) o.fv.density = scene->fluid.density;
  io::CompareOptions co;
  for (const auto& m : parse_mirrors(o.mirrors)) o.fv.mirror.push_back(m);
  if (!o.stations.empty()) co.stations = parse_list(o.stations, "--stations");
  if (scene) {
    for (const auto& i : scene->inlets) co.inlet_names.push_back(i.name);
    for (const auto& x : scene->outlets) co.outlet_names.push_back(x.name);
  } else {
    co.outlet_names = names_from_monitors(o.run, "outflow_m3s_");
  }
  try {
    lbm::LabelGrid grid;
    std::optional<io::FlowField> run;
    std::string run_name = o.run;
    if (case_mode) {
      grid = scene->grid;
    } else {
      if (!fs::is_directory(o.run)) throw io::CompareError(o.run + ": not a run directory (or a .toml case file)");
      const std::string file = io::last_fluid_file(o.run);
      grid = run_grid(file, scene, o.case_file);
      io::FlowField::Options ro;
      run = io::FlowField::read(file, ro);
      run_name = run->description();
    }
    const auto ref = io::FlowField::read(o.ref, o.fv);
    const auto rep = io::compare_fields(grid, run ? &*run : nullptr, ref, co);
    std::cout << io::format_report(rep, run_name, ref.description());
    const std::string out = !o.out.empty() ? o.out : case_mode ? "compare_" + scene->name : (fs::path(o.run) / "compare").string();
    io::write_report_csv(rep, out);
    std::cout << "wrote " << out << "/summary.csv, " << out << "/lines.csv" << std::endl;
    if (!o.no_plot) draw_plot(out);
  } catch (const io::CompareError& e) {
    throw InputError(std::string("compare: ") + e.what());
  }
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("compare", "Cross-check a run against an FV (OpenFOAM) result: pressure drop, split, profiles");
  auto o = std::make_shared<CompareOpts>();
  cmd->add_option("run", o->run, "Directory written by 'proppant run' (last fluid output), or a case file (reference alone)")->required();
  cmd->add_option("reference", o->ref, "foamToVTK output (.vtm/.vtu/legacy .vtk, or its VTK/ directory: latest time), or another run")->required();
  cmd->add_option("--case", o->case_file, "The run's case file: density (for kinematic pressure) and patch names");
  cmd->add_option("--set", o->sets, "Override a key of --case (repeatable)")->allow_extra_args(false);
  cmd->add_option("--density", o->density, "Fluid density (kg/m^3) for a kinematic reference pressure; overrides --case");
  cmd->add_option("--fv-velocity", o->fv.velocity, "Reference velocity array (default: U, else velocity)");
  cmd->add_option("--fv-pressure", o->fv.pressure, "Reference pressure array (default: p, else pressure)");
  cmd->add_option("--fv-pressure-kind", o->fv.pressure_kind, "kinematic (p/rho, OpenFOAM incompressible; x density), dynamic (Pa) or auto")
      ->capture_default_str();
  cmd->add_option("--fv-data", o->fv.data, "Sample the reference's point data (linear in a cell), cell data (cell value) or auto")
      ->capture_default_str();
  cmd->add_option("--stations", o->stations, "Profile stations, m from the inlet plane along the primary centreline (e.g. 0.05,0.1,0.15)");
  cmd->add_option("--mirror", o->mirrors, "AXIS=M: reflect the reference about this plane first (a symmetric half; repeatable)");
  cmd->add_option("--out", o->out, "Directory for summary.csv, lines.csv, compare.png (default: RUN_DIR/compare)");
  cmd->add_flag("--no-plot", o->no_plot, "Do not draw compare.png");
  cmd->footer("Reference pressure: OpenFOAM's incompressible p is kinematic (p/rho) and is multiplied by the\n"
              "density (--case or --density); the run's pressure is gauge in Pa.\n"
              "Examples:\n  proppant compare runs/case2_t bench/openfoam/work/t_u0.33_n8/VTK --case cases/case2_t.toml\n"
              "  proppant compare cases/case2_t.toml bench/openfoam/work/t_u0.33_n16/VTK --stations 0.05,0.1,0.15");
  cmd->callback([o] { compare_command(*o); });
}

}  // namespace proppant::app
