// Vessel files of every format, dispatched by extension (vessel_file.hpp).

#include "hawser/io/vessel_file.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include <fmt/format.h>

namespace hawser::io {

namespace {

/// The six-degree-of-freedom model of the case file (CaseFile::dof).
constexpr int six_dof_model = 6;

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) {
        return static_cast<char>(std::tolower(c));
    });
    return text;
}

/// ".mos (MOSSI), .out (WAMIT), ..." for messages.
std::string accepted_extensions() {
    std::string list;
    for (const auto& e : vessel_extensions) {
        if (!list.empty()) list += ", ";
        list += fmt::format("{} ({})", e.extension, format_name(e.format));
    }
    return list;
}

} // namespace

std::optional<VesselFormat> vessel_format(const std::filesystem::path& path) {
    const std::string extension = lower(path.extension().string());
    for (const auto& e : vessel_extensions)
        if (extension == e.extension) return e.format;
    return std::nullopt;
}

std::string_view format_name(VesselFormat format) {
    switch (format) {
    case VesselFormat::mossi:
        return "MOSSI";
    case VesselFormat::wamit:
        return "WAMIT";
    case VesselFormat::sesam:
        return "SESAM";
    }
    return "unknown";
}

VesselFileOptions vessel_file_options(const CaseFile& case_file) {
    VesselFileOptions options;
    options.gravity = case_file.constants.gravity;
    options.water_density = case_file.constants.water_density;
    options.mossi.dof = DofModel::with_six_dof(case_file.dof == six_dof_model);
    return options;
}

vessel::Vessel read_vessel_file(const std::filesystem::path& path,
                                const VesselFileOptions& options,
                                std::vector<Diagnostic>* warnings) {
    const auto format = vessel_format(path);
    if (!format) {
        throw InputError({path.string(), 0, 0},
                         fmt::format("not a vessel file hawser reads: the extension must be one of "
                                     "{} (any case)",
                                     accepted_extensions()));
    }
    switch (*format) {
    case VesselFormat::mossi: {
        MossiOptions mossi = options.mossi;
        mossi.gravity = options.gravity;
        return read_mossi_file(path, warnings, mossi);
    }
    case VesselFormat::wamit: {
        WamitOptions wamit = options.wamit;
        wamit.density = options.water_density;
        return read_wamit(path, wamit, warnings);
    }
    case VesselFormat::sesam:
        return read_sesam_file(path, options.sesam, warnings);
    }
    HAWSER_ASSERT(false, "read_vessel_file: a format without a reader");
    return {};
}

} // namespace hawser::io
