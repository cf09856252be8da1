#!/usr/bin/python3
"""Golden files of whole analyses (tests/regression/<case>/<name>.json): run, compare, regenerate.

A golden file holds one command of the hawser executable, the format of its output (json or
csv), the tolerances with their reasons, and the expected output:

    {
      "description": "what the command pins",
      "command": ["equilibrium", "{root}/examples/semi-400m/case.toml", "--json"],
      "format": "json",
      "tolerances": {
        "default": {"rtol": 1e-4, "atol": 1e-4, "reason": "..."},
        "fields": [
          {"path": "iterations", "compare": "exact", "reason": "..."},
          {"path": "**.message", "compare": "ignore", "reason": "..."},
          {"path": "forces.total", "rtol": 0, "atol": 1e3, "reason": "..."}
        ]
      },
      "expected": { ... }
    }

`{root}` in an argument stands for the repository root, so a golden file runs from any checkout.
An optional "exit_code" (default 0) is the exit status the command must end with.

Comparison, field by field:
- Objects must have the same keys and arrays the same length; a missing or extra field fails
  and is named.
- A number passes when |got - expected| <= atol + rtol * |expected|. The first rule in "fields"
  whose path matches the field (or one of its parents) decides; the default applies when none
  does. Integers (counts, line numbers) are compared exactly unless a rule gives them a
  tolerance.
- Strings, booleans and nulls are compared exactly, unless a rule says "ignore".
- "compare": "exact" demands equality; "compare": "ignore" skips the field and everything under it.

Paths: `lines[11].tension`, `lf.surge.std`; a CSV cell is `<column>[<row>]`, e.g.
`tension_line1_N[3]`. Patterns: `[*]` any index, `*` (or any fnmatch wildcard) within one key,
`**` any number of levels: `lines[*].tension`, `lf.*.std`, `**.message`, `tension_line*_N`. A
rule's "path" may be a list of patterns.

`regen` rewrites only "expected", keeps a file whose output did not change as it is, and says for
the others whether the new numbers lie within the old tolerances.

Usage:
    scripts/golden.py compare GOLDEN... --hawser build/release/hawser
    scripts/golden.py compare GOLDEN --output saved-output.json   # no run: a saved output
    scripts/golden.py regen [GOLDEN...] --hawser build/release/hawser   # default: every file
    scripts/golden.py audit [GOLDEN...]   # fields a 1 % change would not fail; unused rules

Exit status: 0 pass, 1 a mismatch (or the command failed), 2 a bad golden file or usage.
Standard library only.
"""

from __future__ import annotations

import argparse
import csv
import fnmatch
import glob
import io
import json
import math
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GOLDEN_GLOB = os.path.join(ROOT, "tests", "regression", "*", "*.json")
ROOT_PLACEHOLDER = "{root}"
FORMATS = ("json", "csv")
HEAD_KEYS = ("description", "command", "format", "exit_code", "tolerances")
COMMAND_TIMEOUT = 600.0  # [s] a golden command that takes longer has hung
AUDIT_CHANGE = 0.01  # the relative change every pinned number must fail on


class GoldenError(Exception):
    """A golden file that cannot be used as it stands (exit 2)."""


# ---- paths and patterns ------------------------------------------------------------------------

_TOKEN = re.compile(r"\[(\*|\d+)\]|([^.\[\]]+)|(\.)")


def parse_pattern(pattern: str) -> list[tuple[str, str]]:
    """`lines[*].tension` -> [("key", "lines"), ("index", "*"), ("key", "tension")]."""
    tokens: list[tuple[str, str]] = []
    pos = 0
    while pos < len(pattern):
        m = _TOKEN.match(pattern, pos)
        if not m:
            raise GoldenError(f"bad path pattern '{pattern}' at character {pos + 1}")
        if m.group(1) is not None:
            tokens.append(("index", m.group(1)))
        elif m.group(2) is not None:
            tokens.append(("any", "") if m.group(2) == "**" else ("key", m.group(2)))
        pos = m.end()
    if not tokens:
        raise GoldenError(f"empty path pattern '{pattern}'")
    return tokens


def format_path(path: tuple) -> str:
    out = ""
    for step in path:
        if isinstance(step, int):
            out += f"[{step}]"
        else:
            out += f".{step}" if out else str(step)
    return out or "(top)"


def _step_matches(token: tuple[str, str], step) -> bool:
    kind, text = token
    if kind == "index":
        return isinstance(step, int) and (text == "*" or int(text) == step)
    return not isinstance(step, int) and fnmatch.fnmatchcase(step, text)


def pattern_covers(tokens: list[tuple[str, str]], path: tuple) -> bool:
    """True when the pattern matches `path` or one of its parents (a rule covers a subtree)."""

    def match(t: int, p: int) -> bool:
        if t == len(tokens):
            return True  # the pattern is used up: it matched this path or a parent of it
        if tokens[t][0] == "any":
            return any(match(t + 1, q) for q in range(p, len(path) + 1))
        return p < len(path) and _step_matches(tokens[t], path[p]) and match(t + 1, p + 1)

    return match(0, 0)


# ---- tolerances --------------------------------------------------------------------------------


class Rule:
    def __init__(self, spec: dict, where: str, default: bool = False):
        if not isinstance(spec, dict):
            raise GoldenError(f"{where}: a rule is an object")
        self.path = spec.get("path", "(default)" if default else None)
        reason = spec.get("reason")
        if not isinstance(reason, str) or not reason.strip():
            raise GoldenError(f"{where}: every tolerance needs a one-line 'reason'")
        self.reason = reason
        self.compare = spec.get("compare", "tolerance")
        if self.compare not in ("tolerance", "exact", "ignore"):
            raise GoldenError(f"{where}: 'compare' is 'exact' or 'ignore', not '{self.compare}'")
        if self.compare == "tolerance":
            try:
                self.rtol = float(spec["rtol"])
                self.atol = float(spec["atol"])
            except (KeyError, TypeError, ValueError):
                raise GoldenError(f"{where}: a tolerance rule needs numbers 'rtol' and 'atol'")
            if not (0 <= self.rtol < math.inf and 0 <= self.atol < math.inf):
                raise GoldenError(f"{where}: rtol and atol are finite and not negative")
        if default:
            if self.compare != "tolerance":
                raise GoldenError(f"{where}: the default is a tolerance (rtol, atol)")
            self.tokens = None
        else:
            paths = [self.path] if isinstance(self.path, str) else self.path
            if not (isinstance(paths, list) and paths and all(isinstance(x, str) for x in paths)):
                raise GoldenError(f"{where}: a field rule needs a 'path' (a pattern or a list)")
            self.tokens = [parse_pattern(x) for x in paths]
            self.path = ", ".join(paths)
        self.used = 0

    def describe(self) -> str:
        if self.compare != "tolerance":
            return f"{self.compare} (rule '{self.path}')"
        return f"rtol {self.rtol:g}, atol {self.atol:g} (rule '{self.path}')"


class Tolerances:
    def __init__(self, spec, where: str):
        if not isinstance(spec, dict) or "default" not in spec:
            raise GoldenError(f"{where}: 'tolerances' needs a 'default'")
        unknown = set(spec) - {"default", "fields"}
        if unknown:
            raise GoldenError(f"{where}: unknown keys in 'tolerances': {sorted(unknown)}")
        self.default = Rule(spec["default"], f"{where}: tolerances.default", default=True)
        fields = spec.get("fields", [])
        if not isinstance(fields, list):
            raise GoldenError(f"{where}: 'tolerances.fields' is a list")
        self.fields = [Rule(r, f"{where}: tolerances.fields[{i}]") for i, r in enumerate(fields)]

    def rule_for(self, path: tuple) -> Rule | None:
        """The first field rule covering `path`, or None (then the default decides)."""
        for rule in self.fields:
            if any(pattern_covers(tokens, path) for tokens in rule.tokens):
                return rule
        return None


# ---- golden files ------------------------------------------------------------------------------


class Golden:
    def __init__(self, filename: str):
        self.filename = filename
        self.name = os.path.relpath(filename, ROOT)
        try:
            with open(filename, encoding="utf-8") as f:
                self.data = json.load(f)
        except (OSError, json.JSONDecodeError) as e:
            raise GoldenError(f"{self.name}: cannot read: {e}")
        d = self.data
        if not isinstance(d, dict):
            raise GoldenError(f"{self.name}: a golden file is a JSON object")
        unknown = set(d) - set(HEAD_KEYS) - {"expected"}
        if unknown:
            raise GoldenError(f"{self.name}: unknown keys {sorted(unknown)}")
        command = d.get("command")
        if not (isinstance(command, list) and command and all(isinstance(a, str) for a in command)):
            raise GoldenError(f"{self.name}: 'command' is a non-empty list of strings")
        if d.get("format") not in FORMATS:
            raise GoldenError(f"{self.name}: 'format' is one of {FORMATS}")
        self.exit_code = d.get("exit_code", 0)
        if not isinstance(self.exit_code, int):
            raise GoldenError(f"{self.name}: 'exit_code' is an integer")
        self.tolerances = Tolerances(d.get("tolerances"), self.name)

    @property
    def format(self) -> str:
        return self.data["format"]

    def arguments(self, root: str) -> list[str]:
        return [a.replace(ROOT_PLACEHOLDER, root) for a in self.data["command"]]

    def has_expected(self) -> bool:
        return self.data.get("expected") is not None

    def write(self, expected) -> None:
        out = {k: self.data[k] for k in HEAD_KEYS if k in self.data}
        out["expected"] = expected
        text = dumps(out) + "\n"
        with open(self.filename, "w", encoding="utf-8") as f:
            f.write(text)
        self.data = out


def dumps(value, indent: int = 0) -> str:
    """JSON with two-space indents, short arrays of scalars on one line (reviewable diffs)."""
    pad, inner = "  " * indent, "  " * (indent + 1)
    if isinstance(value, dict):
        if not value:
            return "{}"
        items = [f"{inner}{json.dumps(k)}: {dumps(v, indent + 1)}" for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(value, list):
        if not value:
            return "[]"
        if len(value) <= 8 and not any(isinstance(v, (dict, list)) for v in value):
            one_line = "[" + ", ".join(dumps(v) for v in value) + "]"
            if len(one_line) <= 100:
                return one_line
        return "[\n" + ",\n".join(inner + dumps(v, indent + 1) for v in value) + "\n" + pad + "]"
    return json.dumps(value, allow_nan=False)


# ---- outputs -----------------------------------------------------------------------------------


def parse_csv(text: str):
    """One CSV table -> {header: [cells, row by row]}; numbers become floats."""
    rows = list(csv.reader(io.StringIO(text)))
    while rows and not rows[-1]:
        rows.pop()
    if not rows:
        raise ValueError("no CSV header")
    header = rows[0]
    if len(set(header)) != len(header):
        raise ValueError(f"repeated column names in the header: {header}")
    columns: dict[str, list] = {name: [] for name in header}
    for n, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise ValueError(f"CSV line {n} has {len(row)} fields, the header {len(header)}")
        for name, cell in zip(header, row):
            try:
                value = float(cell)
                columns[name].append(value if math.isfinite(value) else cell)
            except ValueError:
                columns[name].append(cell)
    return columns


def parse_output(text: str, fmt: str):
    if fmt == "json":
        return json.loads(text)
    return parse_csv(text)


def run_command(golden: Golden, hawser: str, root: str) -> tuple[object | None, str | None]:
    """(output, None) or (None, why the command gave no usable output)."""
    args = [hawser] + golden.arguments(root)
    try:
        p = subprocess.run(args, capture_output=True, text=True, timeout=COMMAND_TIMEOUT, cwd=root)
    except (OSError, subprocess.TimeoutExpired) as e:
        return None, f"cannot run {' '.join(args)}: {e}"
    if p.returncode != golden.exit_code:
        tail = "\n".join(p.stderr.strip().splitlines()[-10:])
        return None, (f"{' '.join(args)} exited with {p.returncode}, expected {golden.exit_code}"
                      + (f"; stderr:\n{tail}" if tail else ""))
    try:
        return parse_output(p.stdout, golden.format), None
    except ValueError as e:
        return None, f"the {golden.format.upper()} output of {' '.join(args)} does not parse: {e}"


def read_output(golden: Golden, filename: str):
    try:
        with open(filename, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise GoldenError(f"cannot read the saved output: {e}")
    try:
        return parse_output(text, golden.format)
    except ValueError as e:
        raise GoldenError(f"{filename}: the saved {golden.format.upper()} output does not parse: "
                          f"{e}")


# ---- comparison --------------------------------------------------------------------------------


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _kind(v) -> str:
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "boolean"
    if _is_number(v):
        return "number"
    if isinstance(v, str):
        return "string"
    if isinstance(v, list):
        return "array"
    if isinstance(v, dict):
        return "object"
    return type(v).__name__


def _show(v) -> str:
    if isinstance(v, (dict, list)):
        text = json.dumps(v)
        return text if len(text) <= 60 else f"{_kind(v)} of {len(v)}"
    return json.dumps(v)


class Comparison:
    def __init__(self, tolerances: Tolerances):
        self.tolerances = tolerances
        self.mismatches: list[str] = []
        self.compared = 0

    def fail(self, path: tuple, text: str) -> None:
        self.mismatches.append(f"{format_path(path)}: {text}")

    def run(self, expected, got, path: tuple = ()) -> None:
        rule = self.tolerances.rule_for(path) if path else None
        if rule is not None and rule.compare == "ignore":
            rule.used += 1
            return
        if isinstance(expected, dict):
            if not isinstance(got, dict):
                return self.fail(path, f"expected an object, got {_kind(got)} {_show(got)}")
            for key in expected:
                if key not in got:
                    self.fail(path + (key,), "missing in the output")
            for key in got:
                if key not in expected:
                    self.fail(path + (key,),
                              f"not in the golden file (extra field, value {_show(got[key])})")
            for key in expected:
                if key in got:
                    self.run(expected[key], got[key], path + (key,))
            return
        if isinstance(expected, list):
            if not isinstance(got, list):
                return self.fail(path, f"expected an array, got {_kind(got)} {_show(got)}")
            if len(got) != len(expected):
                return self.fail(path, f"expected {len(expected)} items, got {len(got)}")
            for i, (e, g) in enumerate(zip(expected, got)):
                self.run(e, g, path + (i,))
            return
        self.compared += 1
        if rule is not None:
            rule.used += 1
        if _is_number(expected) and _is_number(got):
            self.number(expected, got, path, rule)
        elif _kind(expected) != _kind(got):
            self.fail(path, f"expected {_kind(expected)} {_show(expected)}, "
                            f"got {_kind(got)} {_show(got)}")
        elif expected != got:
            exact_rule = rule is not None and rule.compare == "exact"
            how = rule.describe() if exact_rule else f"exact: a {_kind(expected)}"
            self.fail(path, f"expected {_show(expected)}, got {_show(got)} [{how}]")

    def number(self, expected, got, path: tuple, rule: Rule | None) -> None:
        if rule is None and isinstance(expected, int):
            if got != expected:
                self.fail(path, f"expected {expected}, got {_show(got)} [exact: an integer]")
            return
        if rule is not None and rule.compare == "exact":
            if got != expected:
                self.fail(path, f"expected {_show(expected)}, got {_show(got)} [{rule.describe()}]")
            return
        r = rule if rule is not None else self.tolerances.default
        allowed = r.atol + r.rtol * abs(expected)
        diff = abs(got - expected)
        if not diff <= allowed:  # also catches a NaN
            rel = f", relative {diff / abs(expected):.2e}" if expected else ""
            self.fail(path, f"expected {_show(expected)}, got {_show(got)}; |difference| {diff:.3e}"
                            f"{rel} > {allowed:.3e} allowed [{r.describe()}]")


def compare(golden: Golden, got) -> Comparison:
    c = Comparison(golden.tolerances)
    c.run(golden.data["expected"], got)
    return c


# ---- audit -------------------------------------------------------------------------------------


def _leaves(value, path: tuple = ()):
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _leaves(v, path + (k,))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from _leaves(v, path + (i,))
    else:
        yield path, value


def audit(golden: Golden) -> list[str]:
    """Numbers that a change of AUDIT_CHANGE of themselves would not fail, and unused rules."""
    lines, loose = [], {}
    compare(golden, golden.data["expected"])  # counts the fields each rule governs
    for path, value in _leaves(golden.data["expected"]):
        if not _is_number(value) or value == 0:
            continue
        rule = golden.tolerances.rule_for(path)
        if rule is not None and rule.compare == "ignore":
            why = f"ignored by '{rule.path}'"
        elif (rule.compare == "exact") if rule is not None else isinstance(value, int):
            continue
        else:
            r = rule if rule is not None else golden.tolerances.default
            if abs(value) * AUDIT_CHANGE > r.atol + r.rtol * abs(value):
                continue
            why = f"{r.describe()} allows {r.atol + r.rtol * abs(value):.3g}"
        pattern = re.sub(r"\[\d+\]", "[*]", format_path(path))
        loose.setdefault((pattern, why), []).append(value)
    for (pattern, why), values in loose.items():
        lo, hi = min(values, key=abs), max(values, key=abs)
        span = (f"{lo:.3g}" if len(values) == 1 else
                f"{len(values)} values, |v| {abs(lo):.3g}..{abs(hi):.3g}")
        lines.append(f"  1 % passes: {pattern} ({span}): {why}")
    for rule in golden.tolerances.fields:
        if rule.used == 0:
            lines.append(f"  rule '{rule.path}' matches no field")
    return lines


# ---- commands ----------------------------------------------------------------------------------


def executable(name: str) -> str:
    """A path to the executable that still holds when the command runs in the repository root."""
    return os.path.abspath(name) if os.path.dirname(name) else name


def golden_files(names: list[str]) -> list[str]:
    files = names or sorted(glob.glob(GOLDEN_GLOB))
    if not files:
        raise GoldenError(f"no golden files ({os.path.relpath(GOLDEN_GLOB, ROOT)})")
    return files


def cmd_compare(args) -> int:
    if args.output and len(args.golden) != 1:
        raise GoldenError("--output compares one golden file")
    if not args.output and not args.hawser:
        raise GoldenError("compare needs --hawser PATH (or --output FILE)")
    status = 0
    for filename in args.golden:
        golden = Golden(filename)
        if not golden.has_expected():
            raise GoldenError(f"{golden.name}: no expected output yet (run regen)")
        if args.output:
            got = read_output(golden, args.output)
        else:
            got, why = run_command(golden, executable(args.hawser), args.root)
            if got is None:
                print(f"FAIL {golden.name}: {why}")
                status = 1
                continue
        c = compare(golden, got)
        if c.mismatches:
            status = 1
            print(f"FAIL {golden.name}: {len(c.mismatches)} mismatches in {c.compared} values")
            for m in c.mismatches:
                print(f"  {m}")
        else:
            print(f"ok   {golden.name}: {c.compared} values")
    return status


def cmd_regen(args) -> int:
    status = 0
    for filename in golden_files(args.golden):
        golden = Golden(filename)
        got, why = run_command(golden, executable(args.hawser), args.root)
        if got is None:
            print(f"FAIL {golden.name}: {why}; left as it was")
            status = 1
            continue
        if golden.has_expected() and golden.data["expected"] == got:
            print(f"same {golden.name}")
            continue
        if golden.has_expected():
            c = compare(golden, got)
            how = (f"{len(c.mismatches)} of {c.compared} values beyond the tolerances"
                   if c.mismatches else "within the tolerances")
        else:
            how = "new"
        golden.write(got)
        print(f"wrote {golden.name} ({how})")
    return status


def cmd_audit(args) -> int:
    for filename in golden_files(args.golden):
        golden = Golden(filename)
        if not golden.has_expected():
            raise GoldenError(f"{golden.name}: no expected output yet (run regen)")
        notes = audit(golden)
        print(f"{golden.name}:" + ("" if notes else " every pinned number fails on a 1 % change"))
        for n in notes:
            print(n)
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="verb", required=True)
    p = sub.add_parser("compare", help="run each golden file's command and compare its output")
    p.add_argument("golden", nargs="+", help="golden file(s)")
    p.add_argument("--hawser", help="the hawser executable")
    p.add_argument("--output", help="compare this saved output instead of running the command")
    p.add_argument("--root", default=ROOT, help="the repository root {root} stands for")
    p.set_defaults(func=cmd_compare)
    p = sub.add_parser("regen", help="rewrite the expected output from the current executable")
    p.add_argument("golden", nargs="*", help="golden file(s) (default: every file)")
    p.add_argument("--hawser", required=True, help="the hawser executable")
    p.add_argument("--root", default=ROOT, help="the repository root {root} stands for")
    p.set_defaults(func=cmd_regen)
    p = sub.add_parser("audit", help="list numbers a 1 %% change would not fail, and unused rules")
    p.add_argument("golden", nargs="*", help="golden file(s) (default: every file)")
    p.set_defaults(func=cmd_audit)
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except GoldenError as e:
        print(f"golden: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
