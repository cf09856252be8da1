#pragma once
// Drawing a PlotFigure (report/plot_figure.hpp) into a file with PLplot's cairo drivers: SVG,
// PNG or PDF, chosen by the file's extension. Part of the library `hawser_plot` (the only code
// that links PLplot). One figure is drawn at a time: render() holds a lock around PLplot, whose
// state is global, so callers on several threads are safe but wait for each other.

#include <filesystem>
#include <optional>
#include <vector>

#include "hawser/report/plot_figure.hpp"

namespace hawser::report {

enum class PlotFormat { svg, png, pdf };

/// The page of a drawing; zero = by the figure's panel count (about 1100 x 760 px per panel,
/// at most two panels a row).
struct RenderOptions {
    int width = 0;  ///< [px] (SVG and PDF: points)
    int height = 0; ///< [px]
};

/// The format an output file's extension names (.svg, .png, .pdf, any case); none for another or
/// no extension.
[[nodiscard]] std::optional<PlotFormat> plot_format(const std::filesystem::path& path);

/// The files one output name stands for: itself when its extension names a format, else the
/// name with .svg and with .png (both, beside each other).
[[nodiscard]] std::vector<std::filesystem::path> plot_files(const std::filesystem::path& output);

/// Whether this build draws (PLplot with its cairo drivers was found when it was configured).
[[nodiscard]] bool plotting_available() noexcept;

/// Draws `figure` into `path` in the format of its extension. InputError at `path` when the
/// extension names no format or the file cannot be written; NotApplicable in a build without
/// PLplot. Non-finite numbers of a series are left out.
void render(const PlotFigure& figure,
            const std::filesystem::path& path,
            const RenderOptions& options = {});

} // namespace hawser::report
