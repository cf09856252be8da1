#!/usr/bin/env bash
# Runs the most complete analysis hawser can do on an example folder and writes every output
# under OUT. Used by `make run` and by the example regression test (which also checks that
# every JSON output parses and every line solved).
set -euo pipefail
hawser=$1
example=$2
out=$3
mooring="$example/mooring.mim"
mkdir -p "$out"

# The case and everything it references.
if [ -f "$example/case.toml" ]; then
    "$hawser" check "$example/case.toml" > "$out/check.txt"
fi

# The environment's spectra and their moments.
if [ -f "$example/case.toml" ]; then
    "$hawser" spectrum "$example/case.toml" > "$out/spectrum.txt"
    "$hawser" spectrum "$example/case.toml" --json > "$out/spectrum.json"
    "$hawser" spectrum "$example/case.toml" --csv > "$out/spectrum.csv"
    # The static external forces on the vessel at its position.
    "$hawser" forces "$example/case.toml" > "$out/forces.txt"
    "$hawser" forces "$example/case.toml" --json > "$out/forces.json"
    # Where the vessel settles in the storm, the positioning-system stiffness there and the
    # restoring force in the direction of the weather.
    "$hawser" equilibrium "$example/case.toml" > "$out/equilibrium.txt"
    "$hawser" equilibrium "$example/case.toml" --json > "$out/equilibrium.json"
    "$hawser" stiffness "$example/case.toml" --json > "$out/stiffness.json"
    "$hawser" restoring "$example/case.toml" --direction 180 --offsets 0:40:5 > "$out/restoring.txt"
    "$hawser" restoring "$example/case.toml" --direction 180 --offsets 0:40:5 --csv > "$out/restoring.csv"
    # The most loaded line (12) breaks at the storm equilibrium.
    "$hawser" transient "$example/case.toml" --break 12 > "$out/transient-break12.txt"
    "$hawser" transient "$example/case.toml" --break 12 --csv > "$out/transient-break12.csv"
    # From the storm equilibrium the winches haul the vessel 10 m north (manual 3.7.4), then the
    # moved system settles; and the yaw restoring moment of the positioning system.
    "$hawser" move "$example/case.toml" --from-equilibrium --by 10,0,0 --winches --equilibrium \
        > "$out/move-winches.txt"
    "$hawser" move "$example/case.toml" --from-equilibrium --by 10,0,0 --winches --equilibrium \
        --json > "$out/move-winches.json"
    # The optimum line tensions at the storm equilibrium (manual 3.7.8): the largest horizontal
    # tension as small as possible with an assumed dynamic offset of 10 m downwind (the weather
    # comes from the south), the winch runs and the equilibrium of the winched system; and the
    # least-squares spread of lines and manual thrusters about their present forces (3.7.9).
    "$hawser" optimise "$example/case.toml" > "$out/optimise.txt"
    "$hawser" optimise "$example/case.toml" --offset 10,0 > "$out/optimise-offset.txt"
    "$hawser" optimise "$example/case.toml" --offset 10,0 --json > "$out/optimise-offset.json"
    "$hawser" optimise "$example/case.toml" --method least-squares > "$out/optimise-ls.txt"
    "$hawser" optimise "$example/case.toml" --method least-squares --json > "$out/optimise-ls.json"
    # The least-squares optimum accepted: the mooring file of the winched system (lines winched,
    # manual thrusters set, the vessel at its equilibrium), what the menus' session goes on with.
    "$hawser" optimise "$example/case.toml" --method least-squares \
        --write-mooring "$out/optimised.mim" > /dev/null 2>&1
    "$hawser" restoring "$example/case.toml" --yaw=-10:10:2 > "$out/restoring-yaw.txt"
    "$hawser" restoring "$example/case.toml" --yaw=-10:10:2 --csv > "$out/restoring-yaw.csv"
    # Plots (docs/user/plot.md): the mooring system in plan and vertical projection, the line
    # profiles and the restoring curve towards the weather, each as SVG and PNG.
    "$hawser" plot "$example/case.toml" layout -o "$out/plot-layout" > /dev/null
    "$hawser" plot "$example/case.toml" profiles -o "$out/plot-profiles" > /dev/null
    "$hawser" plot "$example/case.toml" restoring --direction 180 --offsets 0:40:5 \
        -o "$out/plot-restoring" --data "$out/plot-restoring.json" > /dev/null
    # Clearances (docs/user/distances.md): the least distance between every pair of lines and
    # from each line to the pipeline and the deck outline (CURVE DATA), at the storm equilibrium,
    # and the geometry of lines 1 to 3 there as curves.
    "$hawser" distances "$example/case.toml" --at-equilibrium > "$out/distances.txt"
    "$hawser" distances "$example/case.toml" --at-equilibrium --json \
        --write-geometry "$out/line-geometry.dat" --lines 1,2,3 > "$out/distances.json"
    # The vessel's WF and LF motion statistics about the storm equilibrium, with the LF model
    # matrices, the eigensystem and the iterations of the linearisation.
    "$hawser" motion "$example/case.toml" --matrices > "$out/motion.txt"
    "$hawser" motion "$example/case.toml" --json > "$out/motion.json"
    # The same in the 6-DOF model.
    "$hawser" motion "$example/case-6dof.toml" --matrices > "$out/motion-6dof.txt"
    "$hawser" motion "$example/case-6dof.toml" --json > "$out/motion-6dof.json"
    # Line tensions in the storm: maximum per line and per segment, anchor loads, minimum
    # tensions (quasi-static LF and WF tension, manual 2.6.1.4), 3 and 6 DOF.
    "$hawser" tension "$example/case.toml" > "$out/tension.txt"
    "$hawser" tension "$example/case.toml" --json > "$out/tension.json"
    "$hawser" tension "$example/case.toml" --csv > "$out/tension.csv"
    # The same with the simplified dynamic model (SAM) where it applies (not on lines with buoys
    # or clump weights, nor on the direct-table line: those keep their quasi-static values).
    "$hawser" tension "$example/case.toml" --method sam > "$out/tension-sam.txt" 2> "$out/tension-sam.warnings"
    "$hawser" tension "$example/case.toml" --method sam --json > "$out/tension-sam.json" 2> /dev/null
    "$hawser" tension "$example/case-6dof.toml" > "$out/tension-6dof.txt" 2> /dev/null
    "$hawser" tension "$example/case-6dof.toml" --json > "$out/tension-6dof.json" 2> /dev/null
    # The finite-element dynamics of line 1 (docs/user/line-dynamics.md; the FEM solves any line
    # with a make-up, LINPTY 2 as here too): a 2 m inline fairlead motion of 10 s, and the tension
    # transfer functions, written also as a line transfer function file (Appendix C).
    "$hawser" line-dynamics "$example/case.toml" --line 1 --harmonic inline --amplitude 2 \
        --period 10 --json > "$out/line-dynamics-line1.json"
    "$hawser" line-dynamics "$example/case.toml" --line 1 --harmonic inline --amplitude 2 \
        --period 10 > "$out/line-dynamics-line1.txt"
    "$hawser" line-dynamics "$example/case.toml" --line 1 --transfer-function 0.2:1.6:8 \
        --write-table "$out/line-dynamics-line1.rao" --json > "$out/line-dynamics-transfer-line1.json"
    # The design assessment (docs/user/assess.md): the intact, every one-line-damaged and every
    # transient condition at 12 headings against DNV-OS-E301; its summary ends the run.
    "$hawser" assess "$example/case.toml" --headings 0:330:30 > "$out/assess.txt"
    "$hawser" assess "$example/case.toml" --json > "$out/assess.json"
    # The long-term simulation (docs/user/lts.md): the storm-season hindcast of the example and
    # its scatter diagram, every sea state on every core, with each line's 100-year tension and
    # each segment's fatigue life, and their plots. Exit 1 means some sea states had no answer
    # (the summary says which and why); the files hold every sea state all the same.
    for study in hindcast scatter; do
        input="$example/$study.env"
        [ "$study" = scatter ] && input="$example/scatter.csv"
        status=0
        "$hawser" lts "$example/case.toml" "$input" --restart -q --fatigue \
            -o "$out/$study-RES.DAT" --id "$out/$study-ID_RES.DAT" \
            --json-lines "$out/$study-lts.jsonl" --long-term "$out/$study-long-term.json" \
            > "$out/$study-lts.txt" || status=$?
        [ "$status" -le 1 ] || exit "$status"
        # Debian's interpreter, which has matplotlib (the first python3 on PATH may not).
        /usr/bin/python3 "$(dirname "$0")/plot-long-term.py" "$out/$study-long-term.json" \
            "$out/$study-long-term.png" "semi-400m: long-term tensions and fatigue, $study"
    done
fi

# The menu program in batch (docs/user/mais.md): study.mac answers every prompt; its report
# file STUDY.REP, its plots STUDY-plot-<nn>-<what>.svg, .png, .json (a restoring curve, the plan
# and the vertical projection) and the long-term simulation's RES.DAT and ID_RES.DAT are
# written under OUT/mais. The three hindcast sea states of its LTS cycle give the RES.DAT of `hawser lts` on
# the same records with the same picks, byte for byte.
if [ -f "$example/study.mac" ]; then
    mais="$out/mais"
    rm -rf "$mais" && mkdir -p "$mais"
    for f in study.mac study-cycle.mac mooring.mim vessel.mos hindcast.env case.toml; do
        cp "$example/$f" "$mais/"
    done
    hawser_path=$(cd "$(dirname "$hawser")" && pwd)/$(basename "$hawser")
    (cd "$mais" && echo "@DO study" | "$hawser_path" /BATCH=ON > screen.txt 2>&1) || {
        tail -20 "$mais/screen.txt"; echo "run-example: the menu session failed"; exit 1; }
    awk '!/^'"'"'/ && n < 3 { print; n++ }' "$mais/hindcast.env" > "$mais/three.env"
    (cd "$mais" && "$hawser_path" lts case.toml three.env -q -o cli-RES.DAT --id cli-ID_RES.DAT \
        --pick "TIME1 on ENVFIL;TIME2 on ENVFIL;TIME3 on ENVFIL;TIME4 on ENVFIL;HS on ENVFIL" \
        --pick "TP on ENVFIL;X_pos Equilibrium;Y_pos Equilibrium;YAW      Equilibrium" \
        --pick "Total environmental force,;Largest max total tension, kN" \
        --pick "Line with largest max total tension" > cli-lts.txt)
    cmp -s "$mais/RES.DAT" "$mais/cli-RES.DAT" || {
        echo "run-example: the menu program's RES.DAT differs from hawser lts's"; exit 1; }
fi

# Every line at its initialised position: the manual's line data blocks, and JSON in SI.
"$hawser" line "$mooring" > "$out/lines.txt"
"$hawser" line "$mooring" --json > "$out/lines.json"

# Characteristic table and profile of every line.
lines=$(python3 -c 'import json,sys; print(" ".join(str(l["line"]) for l in json.load(open(sys.argv[1]))["lines"]))' "$out/lines.json")
for n in $lines; do
    "$hawser" characteristics "$mooring" --line "$n" > "$out/characteristic-line$n.txt"
    "$hawser" characteristics "$mooring" --line "$n" --csv > "$out/characteristic-line$n.csv"
    "$hawser" characteristics "$mooring" --line "$n" --json > "$out/characteristic-line$n.json"
    "$hawser" line "$mooring" --line "$n" --profile > "$out/profile-line$n.csv" 2> /dev/null ||
        rm -f "$out/profile-line$n.csv" # lines with a direct characteristic have no profile
done

# The Python example, when the module was built beside the executable: a restoring curve and
# the motion spectra as PNGs, with the interpreter the module was built for.
module_dir="$(dirname "$hawser")/python"
if [ -f "$module_dir/interpreter" ] && compgen -G "$module_dir/hawser*.so" > /dev/null; then
    PYTHONPATH="$module_dir${PYTHONPATH:+:$PYTHONPATH}" "$(cat "$module_dir/interpreter")" \
        "$(dirname "$0")/../examples/python/restoring_and_motion.py" "$out"
fi

# Check what was written: JSON parses, every line converged, tensions are positive.
python3 - "$out" <<'PY'
import glob, json, math, re, sys
out = sys.argv[1]
lines = json.load(open(f"{out}/lines.json"))["lines"]
assert lines, "no lines solved"
for l in lines:
    assert l["fairlead_tension"] > 0, l
for f in glob.glob(f"{out}/characteristic-line*.json"):
    json.load(open(f))
spectrum = json.load(open(f"{out}/spectrum.json"))
waves = spectrum["waves"]
assert abs(sum(waves["weights"]) - 1) < 1e-12, waves["weights"]
assert len(waves["S"]) == len(spectrum["omega"]) and waves["m0"] > 0
forces = json.load(open(f"{out}/forces.json"))
for source in ("wind", "current", "wave_drift"):
    assert forces["sources"][source] is not None, f"{source} force missing"
print(f"hawser: external force {forces['horizontal_force'] / 1e3:.0f} kN towards "
      f"{math.degrees(forces['direction']):.1f} deg")
eq = json.load(open(f"{out}/equilibrium.json"))
assert eq["converged"], eq["message"]
least = min(l["safety_factor"] for l in eq["lines"] if l["intact"])
print(f"hawser: equilibrium offset {eq['offset']:.2f} m towards {math.degrees(eq['offset_direction']):.1f} deg; "
      f"largest tension {max(l['tension'] for l in eq['lines']) / 1e3:.0f} kN, least safety factor {least:.2f}")
move = json.load(open(f"{out}/move-winches.json"))
assert move["converged"], move["message"]
assert move["equilibrium"]["converged"], move["equilibrium"]["message"]
hauled = max(abs(l["winch_change"]) for l in move["lines"])
print(f"hawser: winch move 10 m north: winch runs up to {hauled:.2f} m, tensions change by at most "
      f"{max(abs(l['tension_after'] - l['tension_before']) for l in move['lines']) / 1e3:.1f} kN")
for name in ("layout", "profiles", "restoring"):
    assert open(f"{out}/plot-{name}.svg").read(200).lstrip().startswith("<?xml"), name
    assert open(f"{out}/plot-{name}.png", "rb").read(8) == b"\x89PNG\r\n\x1a\n", name
assert json.load(open(f"{out}/plot-restoring.json"))["panels"][0]["series"], "no restoring series"
distances = json.load(open(f"{out}/distances.json"))
assert distances["converged"] and distances["line_pairs"], distances["message"]
closest = min((p for p in distances["line_curves"] if p["found"]), key=lambda p: p["distance"])
print(f"hawser: least line-line distance at equilibrium "
      f"{min(p['distance'] for p in distances['line_pairs']):.1f} m; line "
      f"{closest['first']['line']} passes {closest['distance']:.1f} m from curve "
      f"{closest['second']['curve']}")
yaw = open(f"{out}/restoring-yaw.csv").read().splitlines()
assert yaw[0].startswith("rotation_deg,") and len(yaw) == 12, yaw[0]
motion = json.load(open(f"{out}/motion.json"))
for key in ("wf", "lf", "lf_eigen", "total", "options"):
    assert key in motion, f"motion.json lacks '{key}'"
modes = ("surge", "sway", "heave", "roll", "pitch", "yaw")
for mode in modes:
    assert set(motion["wf"][mode]) >= {"std", "std_velocity", "std_acceleration", "significant", "Tz", "max"}, mode
lf_modes = [m for m in modes if m in motion["lf"]]
assert len(lf_modes) in (3, 6), lf_modes
for mode in lf_modes:
    assert set(motion["lf"][mode]) >= {"std", "std_wave", "std_wind", "significant", "Tz",
                                       "max_rayleigh", "max_non_gaussian", "max"}, mode
    assert mode in motion["total"], mode
assert len(motion["lf_eigen"]) == 2 * len(lf_modes), motion["lf_eigen"]
assert all(set(e) >= {"real", "imag", "period", "damping_ratio"} for e in motion["lf_eigen"])
assert motion["lf_status"]["converged"], motion["lf_status"]["message"]
wf, lf = motion["wf"]["surge"], motion["lf"]["surge"]
periods = ", ".join("%.0f" % e["period"] for e in motion["lf_eigen"][::2] if e["period"])
print(f"hawser: motion surge WF std {wf['std']:.2f} m, LF std {lf['std']:.2f} m, "
      f"total max {motion['total']['surge']['max']:.2f} m ({motion['options']['extreme']}, "
      f"{motion['options']['duration'] / 3600:g} h); LF natural periods {periods} s")
motion6 = json.load(open(f"{out}/motion-6dof.json"))
assert motion6["lf_status"]["converged"], motion6["lf_status"]["message"]
assert len(motion6["lf"]) == 6 and len(motion6["lf_eigen"]) == 12, sorted(motion6["lf"])
print(f"hawser: 6-DOF motion heave LF std {motion6['lf']['heave']['std']:.3f} m, pitch LF std "
      f"{math.degrees(motion6['lf']['pitch']['std']):.2f} deg, surge total max "
      f"{motion6['total']['surge']['max']:.2f} m")
tension = json.load(open(f"{out}/tension.json"))
assert all(t["status"] == "converged" for t in tension["lines"]), tension["lines"]
for t in tension["lines"]:
    assert t["max_total"] >= t["static"] >= t["min_total"] >= 0, t
    assert t["least_segment_safety_factor"] > 0, t
sam = json.load(open(f"{out}/tension-sam.json"))
dynamic = [t for t in sam["lines"] if t.get("dynamic")]
assert dynamic and all(t["dynamic"]["maximum_side"]["std"] > 0 for t in dynamic), sam["lines"]
assert all(t["not_applicable"] for t in sam["lines"] if not t.get("dynamic")), sam["lines"]
dyn = json.load(open(f"{out}/line-dynamics-line1.json"))
assert dyn["converged"] and dyn["nodes"] and dyn["fairlead_tension_amplitude"] > 0, dyn["message"]
dyn_tf = json.load(open(f"{out}/line-dynamics-transfer-line1.json"))
assert len(dyn_tf["fairlead"]["inline"]) == len(dyn_tf["omega"]) == 8, dyn_tf.keys()
print(f"hawser: line 1 by FEM, 2 m inline at 10 s: tension amplitude "
      f"{dyn['fairlead_tension_amplitude'] / 1e3:.0f} kN at the fairlead, "
      f"{dyn['anchor_tension_amplitude'] / 1e3:.0f} kN at the anchor")
tension6 = json.load(open(f"{out}/tension-6dof.json"))
assert all(t["status"] == "converged" for t in tension6["lines"]), tension6["lines"]
print(f"hawser: {len(lines)} lines solved; sea Hm0 {waves['Hm0']:.2f} m, Tz {waves['Tz']:.2f} s; outputs in {out}/")
# Last, the storm's tension tables (the per-segment one is in tension.txt) and the most loaded
# line.
tables = re.split(r"(?m)^(?= \* )", open(f"{out}/tension.txt").read())
print("".join(t for t in tables if " Line Seg. " not in t and "OPTIONS" not in t).rstrip())
PY

# The example's finite-element variant beside it (examples/semi-400m-fem: LINPTY 3 lines in a
# current profile, docs/theory/fem-line.md), under OUT/fem: the equilibrium, the stiffness, a
# restoring curve, the line tensions and the line data (FEM lines marked "FEM - analysis").
fem_example="${example%/}-fem"
if [ -f "$fem_example/case.toml" ]; then
    mkdir -p "$out/fem"
    "$hawser" equilibrium "$fem_example/case.toml" > "$out/fem/equilibrium.txt"
    "$hawser" equilibrium "$fem_example/case.toml" --json > "$out/fem/equilibrium.json"
    "$hawser" stiffness "$fem_example/case.toml" --json > "$out/fem/stiffness.json"
    "$hawser" restoring "$fem_example/case.toml" --direction 180 --offsets 0:40:10 --csv \
        > "$out/fem/restoring.csv"
    "$hawser" tension "$fem_example/case.toml" > "$out/fem/tension.txt"
    # The WF tensions by the finite-element line model (manual 2.6.3.2) on every line with a
    # make-up.
    "$hawser" tension "$fem_example/case.toml" --method fem --json > "$out/fem/tension-fem.json"
    "$hawser" line "$fem_example/case.toml" > "$out/fem/lines.txt"
    "$hawser" line "$fem_example/case.toml" --json > "$out/fem/lines.json"
    "$hawser" line "$fem_example/case.toml" --line 1 --profile > "$out/fem/profile-line1.csv"
    # A finite-element line's characteristic by its statics (still water), and the lines drawn
    # from their nodes: the plan shows them pushed out of their planes by the current.
    "$hawser" characteristics "$fem_example/mooring.mim" --line 1 > "$out/fem/characteristic-line1.txt"
    "$hawser" plot "$fem_example/case.toml" layout -o "$out/fem/plot-layout" > /dev/null
    "$hawser" plot "$fem_example/case.toml" profiles -o "$out/fem/plot-profiles" > /dev/null
    python3 - "$out/fem" <<'PY'
import json, math, sys
out = sys.argv[1]
eq = json.load(open(f"{out}/equilibrium.json"))
assert eq["converged"], eq["message"]
lines = json.load(open(f"{out}/lines.json"))["lines"]
fem = [l["line"] for l in lines if l["method"] == "finite_element"]
assert fem == [1, 2, 3, 5], fem
tension = json.load(open(f"{out}/tension-fem.json"))
dynamic = [t for t in tension["lines"] if t.get("dynamic")]
assert dynamic and all(t["status"] == "converged" for t in tension["lines"]), tension["lines"]
worst = max(dynamic, key=lambda t: t["max_total"])
print(f"hawser: finite-element example, WF tension by the FEM line model on {len(dynamic)} "
      f"lines: line {worst['line']} WF std {worst['wf']['std'] / 1e3:.0f} kN at the fairlead, "
      f"{worst['dynamic']['maximum_side']['anchor_std'] / 1e3:.0f} kN at the anchor, max total "
      f"{worst['max_total'] / 1e3:.0f} kN")
print(f"hawser: finite-element example: equilibrium offset {eq['offset']:.2f} m towards "
      f"{math.degrees(eq['offset_direction']):.1f} deg; lines {fem} by FEM, largest tension "
      f"{max(l['tension'] for l in eq['lines']) / 1e3:.0f} kN")
PY
fi

# The long-term simulation's summaries.
for study in hindcast scatter; do
    if [ -f "$out/$study-lts.txt" ]; then
        echo
        sed -n '1,/^ \* FATIGUE/p' "$out/$study-lts.txt" | sed '$d'
        grep -E '^ Governing' "$out/$study-lts.txt"
    fi
done

# The menu program's long-term cycle.
if [ -f "$out/mais/RES.DAT" ]; then
    echo
    echo "hawser (menu program, study.mac): $(wc -l < "$out/mais/STUDY.REP") report lines in mais/STUDY.REP;"
    grep '^ Plot [0-9]* written: ' "$out/mais/STUDY.REP" | sed 's/^ /  /'
    echo "RES.DAT of 3 hindcast sea states as hawser lts writes it:"
    cat "$out/mais/RES.DAT"
fi

# Last of all, the design assessment's governing conditions and verdict.
if [ -f "$out/assess.txt" ]; then
    echo
    sed -n '/GOVERNING CONDITIONS/,$p' "$out/assess.txt"
fi
