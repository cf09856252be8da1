#pragma once
// The subcommands of the hawser command line. Each registers its options on the CLI11 app and
// returns the function that runs it (exit code 0 ok, 1 some lines failed).

#include <functional>

#include <CLI/CLI.hpp>

namespace hawser::cli {

using Runner = std::function<int()>;

/// `hawser line FILE.mim [--line N] [--tension T | --distance X] [--json] [--profile]`
Runner add_line_command(CLI::App& app);
/// `hawser characteristics FILE.mim --line N [--csv | --json]`
Runner add_characteristics_command(CLI::App& app);
/// `hawser check case.toml`
Runner add_check_command(CLI::App& app);
/// `hawser spectrum (case.toml | --env LINE) [--omega GRID] [--freq GRID] [--json | --csv]`
Runner add_spectrum_command(CLI::App& app);
/// `hawser forces case.toml [--json]`
Runner add_forces_command(CLI::App& app);
/// `hawser equilibrium case.toml [--json] [--ata-off] [--broken N,...] [--reference-point
/// X,Y[,Z]]`
Runner add_equilibrium_command(CLI::App& app);
/// `hawser stiffness case.toml [--axes vessel|global] [--json] [--ata-off] [--broken N,...]`
Runner add_stiffness_command(CLI::App& app);
/// `hawser restoring case.toml (--direction DEG --offsets GRID | --yaw GRID_DEG) [--csv | --json]
/// [--ata-off] [--broken N,...]`
Runner add_restoring_command(CLI::App& app);
/// `hawser transient case.toml --break LINE... [--dt S] [--duration S] [--rk4] [--csv | --json]
/// [--point X,Y[,Z]] [--direction DEG] [--fixed-point N,E[,Z]] [--keep-final OUT.mim]`
Runner add_transient_command(CLI::App& app);
/// `hawser motion case.toml [--wf | --lf | --both] [--point X,Y[,Z]] [--direction DEG] [--json]
/// [--matrices] [--velocity] [--acceleration] [--ata-off] [--broken N,...]` (exit 1 when the
/// equilibrium or the LF analysis fails)
Runner add_motion_command(CLI::App& app);
/// `hawser tension case.toml [--method quasi-static|sam|external] [--line N] [--json | --csv]
/// [--ata-off] [--broken N,...]` (exit 1 when the equilibrium, the LF motion or a line fails)
Runner add_tension_command(CLI::App& app);
/// `hawser line-dynamics case.toml --line N [--method fem|sam] (--harmonic C --amplitude A
/// --period T | --transfer-function FROM:TO:COUNT [--amplitude A] [--write-table FILE]) [--json]`
/// (exit 1 when the line or its linearisation does not solve)
Runner add_line_dynamics_command(CLI::App& app);
/// `hawser assess case.toml [--code dnv-os-e301|api-rp-2sk] [--consequence-class 1|2]
/// [--headings GRID_DEG] [--method M] [--threads N] [--json | --csv | --summary]` (exit 1 when a
/// condition has no answer)
Runner add_assess_command(CLI::App& app);
/// `hawser worst-environment case.toml [--headings GRID_DEG] [--line N] [--json]` (exit 1 when a
/// heading has no answer)
Runner add_worst_environment_command(CLI::App& app);
/// `hawser lts case.toml ENVFILE [--pick ITEMS]... [--pick-file F] [-o RES.DAT] [--id ID_RES.DAT]
/// [--values-per-record 5|10|100] [--json-lines FILE] [--threads N] [--restart] [--break N,...]
/// [--list-picks]` (exit 1 when some sea state has no answer)
Runner add_lts_command(CLI::App& app);
/// `hawser convert VESSEL OUT.mos [--merge EXTRA]... [--replace]`
Runner add_convert_command(CLI::App& app);
/// `hawser move case.toml (--to X1,X2,HEADING | --by DX1,DX2,DPSI) [--winches | --locked |
/// --reset] [--from-equilibrium] [--broken N,...] [--equilibrium] [--write-mooring OUT.mim]
/// [--json] [--ata-off]`
Runner add_move_command(CLI::App& app);
/// `hawser optimise case.toml [--method minimax|least-squares] [--offset DX,DY] [--fixed N,...]
/// [--min-tension KN] [--max-tension KN] [--weight C] [--no-thrusters] [--at-file-position]
/// [--json] [--ata-off] [--broken N,...]` (exit 1 when no set of tensions holds the vessel or an
/// equilibrium fails, 2 for a problem the method cannot take)
Runner add_optimise_command(CLI::App& app);

/// `hawser distances case.toml [--at-equilibrium] [--kind absolute|horizontal|vertical]
/// [--curves FILE] [--write-geometry FILE [--lines N,...]] [--json] [--ata-off] [--broken N,...]`
/// (exit 1 when the equilibrium fails)
Runner add_distances_command(CLI::App& app);

/// `hawser plot case.toml WHAT [-o FILE] [--data FILE.json]` with WHAT layout, plan, elevation,
/// profiles, characteristic --line N, restoring [--direction D --offsets GRID | --yaw GRID],
/// transient --break N,... or spectrum (exit 1 when the analysis behind the plot failed)
Runner add_plot_command(CLI::App& app);

} // namespace hawser::cli
