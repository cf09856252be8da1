// Writer of the mooring system file (formats.md 2.11): full identifiers, a comment naming the
// fields before each record type, numbers in file units that read back to the same SI doubles.

#include <fstream>

#include <fmt/format.h>

#include "hawser/core/units.hpp"
#include "hawser/io/mooring_file.hpp"

namespace hawser::io {

namespace {

using mooring::MooringSystem;
using Names = std::span<const std::string_view>;
namespace fields = mooring_fields;

/// Text written for a description the reader could not give back (empty or a comment).
constexpr std::string_view empty_description = "(no description)";

std::string quoted_names(Names names) {
    std::string text = "'";
    for (const auto name : names) {
        text += ' ';
        text += name;
    }
    return text;
}

int flag(bool value) {
    return value ? 1 : 0;
}

/// True when the table can be written in the older 5-column form and read back unchanged.
bool fits_five_columns(const line::LineCharacteristic& c) {
    if (!c.five_column_table) return false;
    for (const auto& p : c.table) {
        if (p.transverse != 0.0 ||
            p.vertical != five_column_vertical_tension(p.tension, p.horizontal)) {
            return false;
        }
    }
    return true;
}

class MooringWriter {
public:
    MooringWriter(std::string file, std::vector<Diagnostic>* warnings)
        : file_(std::move(file)), warnings_(warnings) {}

    std::string write(const MooringSystem& system, const MooringWriteOptions& options);

private:
    void emit(std::string_view text) {
        out_ += text;
        out_ += '\n';
        ++line_;
    }
    /// The comment naming the fields of the records that follow it.
    void comment(Names names) {
        emit(quoted_names(names));
        names_ = names;
    }
    void identifier(std::string_view name) {
        emit(name);
        names_ = {};
    }
    void record(const RecordWriter& writer);
    void description(std::string_view text, std::string_view field);
    void warn(std::string message) {
        if (warnings_) warnings_->push_back({{file_, line_, 0}, std::move(message)});
    }

    void write_vessel(const mooring::VesselPosition& vessel);
    void write_line(const mooring::LineData& line);
    void write_characteristic(const line::LineCharacteristic& c);
    void write_table(const line::LineCharacteristic& c);
    void write_make_up(const line::LineCharacteristic& c);
    void write_segment_a(const line::Segment& s, int number);
    void write_segment_b(const line::Segment& s, int number);
    void write_buoy(const line::Buoy& buoy);
    void write_curve(const mooring::Curve& curve);
    void write_thrusters(const mooring::ThrusterSystem& thrusters);
    void write_assistance(const mooring::ThrusterAssistance& a);

    std::string file_;
    std::vector<Diagnostic>* warnings_;
    std::string out_;
    std::size_t line_ = 0;
    Names names_; ///< the fields of the records being written (the last comment)
};

std::string MooringWriter::write(const MooringSystem& system, const MooringWriteOptions& options) {
    emit("' Mooring system file (MIMOSA format) written by hawser");
    if (options.mooring) {
        if (system.vessel) write_vessel(*system.vessel);
        for (const auto& line : system.lines)
            write_line(line);
        for (const auto& c : system.characteristics)
            write_characteristic(c);
        for (const auto& buoy : system.buoys)
            write_buoy(buoy);
        for (const auto& curve : system.curves)
            write_curve(curve);
    }
    if (options.thrusters) {
        if (system.thrusters) write_thrusters(*system.thrusters);
        if (system.assistance) write_assistance(*system.assistance);
    }
    identifier("END");
    return std::move(out_);
}

void MooringWriter::record(const RecordWriter& writer) {
    bool exact = true;
    std::string text;
    try {
        text = writer.str(&exact, names_);
    } catch (const InputError& e) { // a number of the model that is not finite
        throw located(e, {file_, line_ + 1, 0});
    }
    emit(text);
    if (!exact) {
        warn(fmt::format("numbers shortened to fit {} columns; reading the file back gives "
                         "slightly different values",
                         free_format::line_width));
    }
}

void MooringWriter::description(std::string_view text, std::string_view field) {
    std::string line(text);
    for (char& c : line) {
        if (c == '\n') c = ' ';
    }
    std::string value = text_record_value(line);
    while (!value.empty() && value.front() == '\'')
        value = text_record_value(value.substr(1));
    if (value.empty()) value = empty_description;
    if (value != text) {
        warn(fmt::format("{} \"{}\" written as \"{}\" (a text record holds at most {} "
                         "characters, cannot be blank and cannot start with ')",
                         field,
                         text,
                         value,
                         free_format::text_width));
    }
    emit(value);
}

void MooringWriter::write_vessel(const mooring::VesselPosition& vessel) {
    identifier("VESSEL POSITION");
    emit("' CHMOOR");
    description(vessel.description, "CHMOOR");
    comment(fields::vessel_position);
    record(RecordWriter().real(vessel.x1).real(vessel.x2).real(vessel.x3).real(vessel.heading,
                                                                               units::degree));
}

void MooringWriter::write_line(const mooring::LineData& line) {
    using mooring::LineInitialisation;
    identifier("LINE DATA");
    comment(fields::line);
    record(RecordWriter()
               .integer(line.number)
               .integer(line.characteristic)
               .integer(static_cast<int>(line.initialisation))
               .integer(flag(line.winch_operable))
               .integer(flag(line.intact)));
    RecordWriter fairlead;
    fairlead.real(line.fairlead.x()).real(line.fairlead.y());
    if (line.breaking_strength) {
        comment(fields::fairlead);
        fairlead.real(*line.breaking_strength, units::kN);
    } else {
        comment(Names(fields::fairlead).first(2));
    }
    record(fairlead);
    switch (line.initialisation) {
    case LineInitialisation::fairlead_tension:
        comment(fields::by_tension);
        record(RecordWriter()
                   .real(line.angle, units::degree)
                   .real(line.tension, units::kN)
                   .real(line.winch_run));
        break;
    case LineInitialisation::horizontal_distance:
        comment(fields::by_distance);
        record(RecordWriter()
                   .real(line.angle, units::degree)
                   .real(line.horizontal_distance)
                   .real(line.winch_run));
        break;
    case LineInitialisation::anchor_position:
        comment(fields::by_anchor);
        record(RecordWriter().real(line.anchor.x()).real(line.anchor.y()).real(line.winch_run));
        break;
    }
}

void MooringWriter::write_characteristic(const line::LineCharacteristic& c) {
    const bool direct = c.source == line::CharacteristicSource::direct_table;
    identifier("LINE CHARACTERISTICS DATA");
    comment(fields::characteristic);
    record(RecordWriter().integer(c.number));
    comment(fields::characteristic_type);
    const auto points = direct ? static_cast<long long>(c.table.size()) : c.points;
    record(RecordWriter()
               .integer(static_cast<int>(c.source))
               .integer(points)
               .integer(c.vertical_levels));
    if (direct) {
        write_table(c);
    } else {
        write_make_up(c);
    }
}

void MooringWriter::write_table(const line::LineCharacteristic& c) {
    const bool five = fits_five_columns(c);
    if (five) {
        comment(fields::table_five);
    } else {
        comment(fields::table);
    }
    for (const auto& p : c.table) {
        RecordWriter row;
        row.real(p.horizontal_distance).real(p.tension, units::kN).real(p.horizontal, units::kN);
        if (!five) row.real(p.transverse, units::kN).real(p.vertical, units::kN);
        row.real(p.suspended_length).real(p.anchor_tension, units::kN);
        record(row);
    }
}

void MooringWriter::write_make_up(const line::LineCharacteristic& c) {
    comment(fields::make_up);
    record(RecordWriter()
               .integer(static_cast<long long>(c.segments.size()))
               .integer(flag(c.seabed_contact))
               .integer(flag(c.current_on_line)));
    comment(fields::seabed);
    record(RecordWriter()
               .real(c.seabed_slope, units::degree)
               .real(c.fairlead_z)
               .real(c.anchor_z)
               .real(c.max_tension, units::kN)
               .real(c.friction));
    // Block form: all segment lines A, then each segment line B with its stress-strain
    // lines.
    comment(fields::segment_a);
    for (std::size_t i = 0; i < c.segments.size(); ++i) {
        write_segment_a(c.segments[i], static_cast<int>(i + 1));
    }
    bool need_comment = true;
    for (std::size_t i = 0; i < c.segments.size(); ++i) {
        const line::Segment& s = c.segments[i];
        if (need_comment) comment(fields::segment_b);
        write_segment_b(s, static_cast<int>(i + 1));
        need_comment = s.is_nonlinear();
        if (!s.is_nonlinear()) continue;
        comment(fields::stress_strain);
        for (const auto& p : s.stress_strain) {
            record(RecordWriter().real(p.stress, units::kN_per_m2).real(p.strain));
        }
    }
}

void MooringWriter::write_segment_a(const line::Segment& s, int number) {
    const auto points = s.is_nonlinear() ? static_cast<long long>(s.stress_strain.size()) : 1;
    RecordWriter writer;
    writer.integer(number)
        .integer(0)
        .integer(s.elements)
        .integer(s.buoy)
        .real(s.length)
        .integer(points)
        .real(s.breaking_strength, units::kN);
    if (s.istrain_given || s.wf_elasticity != line::WaveFrequencyElasticity::given_modulus) {
        writer.integer(static_cast<int>(s.wf_elasticity));
    }
    record(writer);
}

void MooringWriter::write_segment_b(const line::Segment& s, int number) {
    record(RecordWriter()
               .integer(number)
               .real(s.diameter)
               .real(s.modulus, units::kN_per_m2)
               .real(s.elasticity_factor)
               .real(s.w, units::kN_per_m)
               .real(s.weight_ratio)
               .real(s.drag_normal)
               .real(s.drag_longitudinal));
}

void MooringWriter::write_buoy(const line::Buoy& buoy) {
    identifier("BUOY DATA");
    comment(fields::buoy);
    record(RecordWriter()
               .integer(buoy.number)
               .integer(static_cast<long long>(buoy.force.size()))
               .integer(buoy.drag_type));
    comment(fields::buoy_force);
    for (const auto& p : buoy.force)
        record(RecordWriter().real(p.z).real(p.force, units::kN));
    comment(fields::buoy_drag);
    record(RecordWriter()
               .real(buoy.drag_horizontal, units::kN)
               .real(buoy.drag_vertical, units::kN)
               .real(buoy.mass, units::tonne)
               .real(buoy.added_mass_horizontal)
               .real(buoy.added_mass_vertical));
}

void MooringWriter::write_curve(const mooring::Curve& curve) {
    identifier("CURVE DATA");
    emit("' CHCURV");
    description(curve.description, "CHCURV");
    comment(fields::curve);
    record(RecordWriter()
               .integer(static_cast<long long>(curve.nodes.size()))
               .word(curve.global ? "GLOBAL" : "LOCAL"));
    comment(fields::node);
    for (std::size_t i = 0; i < curve.nodes.size(); ++i) {
        const Vec3& node = curve.nodes[i];
        record(RecordWriter()
                   .integer(static_cast<long long>(i + 1))
                   .real(node.x())
                   .real(node.y())
                   .real(node.z()));
    }
}

void MooringWriter::write_thrusters(const mooring::ThrusterSystem& thrusters) {
    identifier("THRUSTER DATA");
    emit("' CHTRUS");
    description(thrusters.description, "CHTRUS");
    comment(fields::thruster_count);
    record(RecordWriter().integer(static_cast<long long>(thrusters.thrusters.size())));
    comment(fields::thruster);
    for (std::size_t i = 0; i < thrusters.thrusters.size(); ++i) {
        const mooring::Thruster& t = thrusters.thrusters[i];
        record(RecordWriter()
                   .integer(static_cast<long long>(i + 1))
                   .real(t.position.x())
                   .real(t.position.y())
                   .real(t.force, units::kN)
                   .real(t.direction, units::degree)
                   .integer(static_cast<int>(t.kind))
                   .real(t.capacity, units::kN)
                   .integer(static_cast<int>(t.control)));
    }
}

void MooringWriter::write_assistance(const mooring::ThrusterAssistance& a) {
    identifier("AUTOMATIC THRUSTER ASSISTANCE DATA");
    emit("' CHATA");
    description(a.description, "CHATA");
    const auto matrix = [&](const Mat3& m, std::string_view name) {
        emit(fmt::format("' {0}(I,1) {0}(I,2) {0}(I,3), rows I = 1, 2, 3", name));
        names_ = {};
        for (Eigen::Index row = 0; row < 3; ++row) {
            const double unit = row < 2 ? units::kN : units::kNm;
            record(
                RecordWriter().real(m(row, 0), unit).real(m(row, 1), unit).real(m(row, 2), unit));
        }
    };
    matrix(a.position_gain, "ATASTIF");
    matrix(a.velocity_gain, "ATADAMP");
    comment(fields::target);
    record(
        RecordWriter().real(a.target.x()).real(a.target.y()).real(a.target_heading, units::degree));
    comment(fields::reference_point);
    record(RecordWriter().real(a.reference_point.x()).real(a.reference_point.y()));
    comment(fields::constant_force);
    record(RecordWriter()
               .real(a.constant_force.x(), units::kN)
               .real(a.constant_force.y(), units::kN)
               .real(a.constant_force.z(), units::kNm));
    const bool default_mask = a.mask[0] && a.mask[1] && a.mask[2] && !a.heading_priority;
    if (!a.mask_given && default_mask) return; // the file had no AT-11/AT-12: keep it so
    comment(fields::mask);
    record(
        RecordWriter().integer(flag(a.mask[0])).integer(flag(a.mask[1])).integer(flag(a.mask[2])));
    comment(fields::heading_priority);
    record(RecordWriter().integer(flag(a.heading_priority)));
}

} // namespace

std::string write_mooring_file(const mooring::MooringSystem& system,
                               const MooringWriteOptions& options,
                               std::vector<Diagnostic>* warnings) {
    return MooringWriter("<output>", warnings).write(system, options);
}

void write_mooring_file(const mooring::MooringSystem& system,
                        const std::filesystem::path& path,
                        const MooringWriteOptions& options,
                        std::vector<Diagnostic>* warnings) {
    const std::string text = MooringWriter(path.string(), warnings).write(system, options);
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw InputError({path.string()}, "cannot write the mooring system file");
}

} // namespace hawser::io
