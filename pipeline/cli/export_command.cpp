#include "cli/export_command.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "cli/common_options.hpp"
#include "io/export_extxyz.hpp"
#include "io/export_lammps_dump.hpp"
#include "io/export_xdmf.hpp"
#include "io/output_path.hpp"

namespace gp::cli {
namespace {

struct ExportOptions {
  std::string file;
  std::string format;
  std::string out;
  std::string packing;
  std::size_t run = 0;
};

// The default output: FILE with the format's extension, beside it.
std::filesystem::path default_out(const std::string& file, const std::string& format) {
  std::filesystem::path p(file);
  return p.replace_extension(format == "extxyz" ? ".xyz" : format == "xdmf" ? ".xdmf" : ".dump");
}

void run(const ExportOptions& o) {
  const std::filesystem::path out = o.out.empty() ? default_out(o.file, o.format) : std::filesystem::path(o.out);
  // Never over an input (the file, or the packing of a response file) nor a non-regular file.
  std::vector<std::filesystem::path> inputs{o.file};
  if (!o.packing.empty()) inputs.emplace_back(o.packing);
  io::check_output_path(out, inputs);
  if (o.format == "xdmf") io::check_output_path(io::xdmf_data_path(out), inputs);
  const io::ParticleTable table = io::particle_table_of_file(o.file, o.run, o.packing);
  if (o.format == "extxyz") {
    io::write_extxyz(out, table);
  } else if (o.format == "lammps-dump") {
    io::write_lammps_dump(out, table);
  } else {
    io::write_xdmf(out, table);
    std::cout << io::xdmf_data_path(out).string() << '\n';
  }
  std::cout << out.string() << '\n';
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export", "Write a packing or response file as extended XYZ (OVITO), XDMF + HDF5 (ParaView) or a LAMMPS dump");
  cmd->add_option("file", o->file, "Packing or response file (HDF5)")->required();
  cmd->add_option("--format", o->format, "extxyz, xdmf or lammps-dump")
      ->required()
      ->check(CLI::IsMember({"extxyz", "xdmf", "lammps-dump"}));
  cmd->add_option("--out", o->out, "File to write (default: FILE with .xyz, .xdmf or .dump; xdmf adds NAME.particles.h5)")
      ->check(non_empty_path());
  cmd->add_option("--run", o->run, "Response run to export (run_<r>, methods outer, delta_d inner)")
      ->capture_default_str();
  cmd->add_option("--packing", o->packing,
                  "Packing file of a response file (default: its packing_file attribute, looked up beside it first)");
  cmd->callback([o] { run(*o); });
}

}  // namespace gp::cli
