#pragma once
// The design assessment of a mooring (docs/user/assess.md): for each heading the intact system,
// every one-line-damaged system (the line removed, a new equilibrium, its motion and tensions)
// and the transient after each line breaks from the intact equilibrium (the largest tension of
// the run with the significant WF and LF tension added, manual 3.7.10), every line checked
// against DNV-OS-E301 or API RP 2SK (assess/criteria.hpp), with the anchor uplift, slack and
// offset checks. The (heading, condition) pairs run in parallel; the results are in a fixed
// order whatever the number of threads.

#include <optional>
#include <vector>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/status.hpp"
#include "hawser/assess/criteria.hpp"
#include "hawser/assess/headings.hpp"
#include "hawser/tension/line_tension.hpp"

namespace hawser::analysis {

struct AssessRequest {
    /// Replace the case file's [assessment] code and consequence class when given.
    std::optional<assess::DesignCode> code;
    std::optional<int> consequence_class;
    /// Wave propagation directions, global [rad]; empty = the case's own direction only.
    std::vector<double> headings;
    /// The tension options; absent = the case file's ([tension]).
    std::optional<tension::TensionOptions> tension;
    bool damaged = true;   ///< the one-line-damaged conditions
    bool transient = true; ///< the transients after each line break
    /// Threads of the (heading, condition) loop; 0 = as many as the machine has.
    int threads = 0;
};

/// One line's check in one condition: the segment (or fairlead) of the largest utilisation.
struct LineAssessment {
    int line = 0;
    int segment = 0; ///< 1-based from the anchor; 0 = the line as a whole (direct-table line)
    tension::TensionMethod method = tension::TensionMethod::quasi_static; ///< as used
    assess::AnalysisType analysis_type = assess::AnalysisType::quasi_static;
    assess::CharacteristicTension tension; ///< T_c,mean, the extreme tension and the MBS
    std::optional<double> min_tension;     ///< least fairlead tension; none in a transient [N]
    assess::TensionCheck check;
    bool uplift = false;         ///< the anchor is lifted at the maximum
    bool uplift_allowed = false; ///< the case file allows it for this line
    bool slack = false;          ///< the least tension reaches zero
    bool pass = false;           ///< tension, uplift and slack checks all pass
};

/// One (heading, condition): its status, its lines' checks and the offset check.
struct ConditionAssessment : AnalysisStatus {
    double heading = 0.0; ///< wave propagation direction, global [rad]
    assess::Condition condition = assess::Condition::intact;
    std::optional<int> broken_line; ///< the removed (damaged) or breaking (transient) line
    /// Intact and damaged: every intact line; transient: the line of the largest tension of the
    /// run (the one 3.7.10 adds the motions to).
    std::vector<LineAssessment> lines;
    /// Intact, damaged: the mean offset from the mooring file's position plus the extreme
    /// horizontal motion; transient: the largest offset of the run [m]. None when not found.
    std::optional<double> offset;
    std::optional<double> allowed_offset; ///< [m]
    bool offset_pass = true;
    double utilisation = 0.0; ///< the largest of its lines' [-]
    /// The analysis answered and every check passed (a condition without an answer fails).
    bool pass = false;
};

/// Where a line (or the system) is closest to failing.
struct GoverningCondition {
    std::size_t condition = 0; ///< index into AssessAnalysis::conditions
    int line = 0;
    double utilisation = 0.0; ///< [-]
};

struct AssessAnalysis : AnalysisStatus {
    assess::AssessmentOptions options; ///< as applied (the case file's, the request's choices)
    tension::TensionOptions tension;   ///< the tension options used
    std::vector<double> headings;      ///< [rad]
    /// Heading by heading in the order asked: intact, damaged by line, transient by line.
    std::vector<ConditionAssessment> conditions;
    /// Per line in the order of the mooring file: its governing condition.
    std::vector<GoverningCondition> governing_lines;
    std::optional<GoverningCondition> governing; ///< the largest utilisation of all
    bool pass = false;                           ///< every condition passed
};

/// The assessment of the case in its sea state turned to each heading. InputError as `tension`
/// and `transient` for a case without the vessel data they need, for a consequence class other
/// than 1 or 2, or for a line without breaking strength. A condition whose analysis fails keeps
/// its status and fails; the result's status is then numerical_failure, naming the conditions.
[[nodiscard]] AssessAnalysis assess(const Case& c, const AssessRequest& request = {});

} // namespace hawser::analysis
