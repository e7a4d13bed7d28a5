# Writes table.json, the malformed-input table (tests/malformed/README.md). Edit the lists here and
# rerun `python3 tests/malformed/cases.py`; both runners read table.json.
import json
C = []
def case(id, fmt, edits, expect, message=None, npm=True, tol=0.0, cli_message=None):
    c = {"id": id, "format": fmt, "edits": edits, "expect": expect}
    if message is not None: c["message"] = message
    if cli_message is not None: c["cliMessage"] = cli_message
    if not npm: c["npm"] = False
    if tol: c["tolerance"] = tol
    C.append(c)
R = lambda a, b, all=False: {"op": "replace", "from": a, "to": b, **({"all": True} if all else {})}
files = {"asf": "skeleton.asf", "amc": "a.amc", "manifest": "motions.tsv", "curve": "a.csv"}

# The same text problems for every format (io/text_lines.hpp).
for fmt, f in files.items():
    case(f"{fmt}-bom", fmt, [{"op": "prepend", "text": "\\xEF\\xBB\\xBF"}], "accept")
    case(f"{fmt}-crlf", fmt, [{"op": "eol", "text": "\r\n"}], "accept")
    case(f"{fmt}-cr-only", fmt, [{"op": "eol", "text": "\r"}], "accept")
    case(f"{fmt}-bom-crlf", fmt, [{"op": "eol", "text": "\r\n"}, {"op": "prepend", "text": "\\xEF\\xBB\\xBF"}], "accept")
    case(f"{fmt}-trailing-spaces", fmt, [{"op": "suffix-lines", "text": "   "}], "accept")
    case(f"{fmt}-trailing-tab", fmt, [{"op": "suffix-lines", "text": "\t"}], "accept")
    case(f"{fmt}-blank-lines", fmt, [{"op": "append", "text": "\n\n  \n"}], "accept")
    case(f"{fmt}-comment-line", fmt, [{"op": "append", "text": "# a comment at the end\n"}], "accept")
    case(f"{fmt}-utf8-comment", fmt, [{"op": "append", "text": "# caf\\xC3\\xA9 \\xE2\\x82\\xAC\n"}], "accept")
    case(f"{fmt}-no-final-newline", fmt, [{"op": "strip-final-newline"}], "accept")
    case(f"{fmt}-nul-line2", fmt, [{"op": "insert-at-line", "line": 2, "column": 3, "text": "\\x00"}], "fail",
         f"{f}:2: column 3: contains a NUL byte (expected a text file; is this a binary file?)")
    case(f"{fmt}-latin1-line3", fmt, [{"op": "insert-at-line", "line": 3, "column": 1, "text": "\\xE9"}], "fail",
         f"{f}:3: column 1: byte \\xE9 is not UTF-8 text (expected UTF-8 or ASCII; save the file as UTF-8)", npm=False)
    case(f"{fmt}-utf16", fmt, [{"op": "utf16le"}], "fail", f"{f}:1: column 1: byte \\xFF is not UTF-8 text", npm=False)
    case(f"{fmt}-empty", fmt, [{"op": "set", "text": ""}], "fail", f"{f}")
    case(f"{fmt}-half", fmt, [{"op": "truncate-lines", "keep": 0.5}], "accept-different" if fmt == "curve" else "fail", f)

# ASF
case("asf-direction-huge", "asf", [R("    direction 0 1 0\n    length 2\n    axis 10 -20 30 XYZ\n    dof rx ry rz\n", "    direction 0 1e200 0\n    length 2\n    axis 10 -20 30 XYZ\n    dof rx ry rz\n")], "accept")
case("asf-direction-tiny", "asf", [R("    direction 0 1 0\n    length 2\n    axis 10 -20 30 XYZ\n    dof rx ry rz\n", "    direction 0 1e-200 0\n    length 2\n    axis 10 -20 30 XYZ\n    dof rx ry rz\n")], "accept")
case("asf-direction-denormal", "asf", [R("    direction 0 1 0\n    length 2\n    axis 10 -20 30 XYZ\n    dof rx ry rz\n", "    direction 0 4e-320 0\n    length 2\n    axis 10 -20 30 XYZ\n    dof rx ry rz\n")], "accept")
case("asf-direction-scaled", "asf", [R("direction 0 1 0", "direction 0 7.5 0", True)], "accept")
case("asf-direction-zero", "asf", [R("name lowerback\n    direction 0 1 0", "name lowerback\n    direction 0 0 0")], "fail", "skeleton.asf:16: direction of lowerback: is the zero vector")
case("asf-direction-overflow", "asf", [R("name lowerback\n    direction 0 1 0", "name lowerback\n    direction 0 1e999 0")], "fail", "skeleton.asf:19: direction")
case("asf-direction-nan", "asf", [R("name lowerback\n    direction 0 1 0", "name lowerback\n    direction 0 nan 0")], "fail", "skeleton.asf:19: direction")
case("asf-direction-short", "asf", [R("name lowerback\n    direction 0 1 0", "name lowerback\n    direction 0 1")], "fail", "skeleton.asf:19: direction")
case("asf-length-text", "asf", [R("name lowerback\n    direction 0 1 0\n    length 2", "name lowerback\n    direction 0 1 0\n    length two")], "fail", "skeleton.asf:20: length")
case("asf-unknown-section", "asf", [R(":documentation", ":docs")], "fail", "skeleton.asf:8: section: unknown section ':docs'")
case("asf-duplicate-bone", "asf", [R("name upperback", "name lowerback")], "fail", "skeleton.asf:27:")
case("asf-missing-hierarchy-end", "asf", [{"op": "truncate-lines", "drop-last": 1}], "fail", "skeleton.asf")
case("asf-bad-dof", "asf", [R("dof rx ry rz", "dof rx ry rq")], "fail", "skeleton.asf:22: dof")
case("asf-bad-axis-order", "asf", [R("axis 10 -20 30 XYZ", "axis 10 -20 30 XYQ")], "fail", "skeleton.asf:21: axis")
case("asf-tabs-for-spaces", "asf", [R("    ", "\t", True)], "accept")
case("asf-uppercase-keywords", "asf", [R("begin", "BEGIN", True), R("end\n", "END\n", True)], "accept")
case("asf-escape-in-name", "asf", [R(":name synthetic", ":name syn\\x1B[31mthetic"), R("    root lowerback\n", "    root lower\\x1Bback\n")], "fail", "unknown bone 'lower\\x1Bback'")
case("asf-limits-inf", "asf", [R("limits (-180 180) (-180 180) (-180 180)", "limits (-inf inf) (-180 180) (-180 180)")], "accept")
case("asf-hierarchy-unknown-bone", "asf", [R("    root lowerback\n", "    root lowerbak\n")], "fail", "skeleton.asf")
case("asf-negative-length", "asf", [R("name lowerback\n    direction 0 1 0\n    length 2", "name lowerback\n    direction 0 1 0\n    length -2")], "fail", "skeleton.asf:20: length")

# AMC
case("amc-missing-bone-line", "amc", [R("lwrist ", "lwristx ")], "fail", "a.amc:15: bone: unknown bone 'lwristx' (not in the skeleton)")
case("amc-too-few-values", "amc", [{"op": "line", "line": 6, "text": "lowerback 3.2436 6.4493"}], "fail", "a.amc:6: lowerback")
case("amc-too-many-values", "amc", [{"op": "line", "line": 6, "text": "lowerback 3.2436 6.4493 9.5793 1"}], "fail", "a.amc:6: lowerback")
case("amc-nan-value", "amc", [{"op": "line", "line": 6, "text": "lowerback 3.2436 nan 9.5793"}], "fail", "a.amc:6:")
case("amc-overflow-value", "amc", [{"op": "line", "line": 6, "text": "lowerback 3.2436 1e999 9.5793"}], "fail", "a.amc:6:")
case("amc-angle-huge", "amc", [{"op": "line", "line": 6, "text": "lowerback 3.2436 2e9 9.5793"}], "fail", "a.amc:6: lowerback ry: '2e9' degrees is not a recorded angle (at most 1e9 degrees)")
case("amc-angle-unwrapped", "amc", [{"op": "line", "line": 6, "text": "lowerback 3.2436 36006.4493 9.5793"}], "accept", tol=1e-9)
case("amc-hex-value", "amc", [{"op": "line", "line": 6, "text": "lowerback 3.2436 0x10 9.5793"}], "fail", "a.amc:6:")
case("amc-comma-decimal", "amc", [{"op": "line", "line": 6, "text": "lowerback 3,2436 6.4493 9.5793"}], "fail", "a.amc:6:")
case("amc-frame-skipped", "amc", [{"op": "line", "line": 26, "text": "3"}], "fail", "a.amc:26: frame")
case("amc-frame-negative", "amc", [{"op": "line", "line": 4, "text": "-1"}], "fail", "a.amc:4: frame number: must be >= 0")
case("amc-bone-twice", "amc", [{"op": "line", "line": 7, "text": "lowerback 1 2 3"}], "fail", "a.amc:7:")
case("amc-unknown-keyword", "amc", [R(":DEGREES", ":GRADIANS")], "fail", "a.amc:3: header: unknown keyword ':GRADIANS'")
case("amc-tabs-between-values", "amc", [R(" ", "\t", True)], "accept")
case("amc-plus-signs", "amc", [R(" 3.2436", " +3.2436")], "accept")
case("amc-exponent", "amc", [R(" 3.2436 ", " 0.32436e1 ")], "accept")
case("amc-lowercase-keywords", "amc", [R(":FULLY-SPECIFIED", ":fully-specified"), R(":DEGREES", ":degrees")], "accept")
case("amc-bones-reordered", "amc", [R("lowerback 3.2436 6.4493 9.5793\nupperback 9.1041\n", "upperback 9.1041\nlowerback 3.2436 6.4493 9.5793\n")], "accept")
case("amc-range-beyond-end", "manifest", [R("run\tb.amc\tskeleton.asf\t2\t12", "run\tb.amc\tskeleton.asf\t2\t40")], "fail", "frame range [2, 40) is not a range of >= 2 frames within [0, 12)", cli_message="clip b.amc (")

# Manifest
case("manifest-bad-header", "manifest", [R("label\tamc", "name\tamc")], "fail", "motions.tsv:1: header: got 'name\\tamc\\tasf\\tstart\\tend' (expected the tab-separated header 'label amc asf start end', or 'label amc asf' for whole files)")
case("manifest-header-upper", "manifest", [R("label\tamc\tasf\tstart\tend", "LABEL\tAMC\tASF\tSTART\tEND")], "accept")
case("manifest-spaces-not-tabs", "manifest", [R("walk\ta.amc\tskeleton.asf\t0\t12", "walk a.amc skeleton.asf 0 12")], "fail", "motions.tsv:2: amc: missing or empty (the row ends after 1 field) (expected 5: label, amc, asf, start, end; '-' in start and end for the whole file)")
case("manifest-six-fields", "manifest", [R("walk\ta.amc\tskeleton.asf\t0\t12", "walk\ta.amc\tskeleton.asf\t0\t12\textra")], "fail", "motions.tsv:2: row: has 6 tab-separated fields (expected 5: label, amc, asf, start, end; '-' in start and end for the whole file)")
case("manifest-empty-field", "manifest", [R("walk\ta.amc\tskeleton.asf\t0\t12", "walk\ta.amc\tskeleton.asf\t0\t12\t")], "accept")
case("manifest-empty-label", "manifest", [R("walk\ta.amc", " \ta.amc")], "fail", "motions.tsv:2: label: is empty")
case("manifest-start-text", "manifest", [R("\t0\t12", "\tzero\t12")], "fail", "motions.tsv:2: start: 'zero' is not an integer frame index")
case("manifest-start-negative", "manifest", [R("\t0\t12", "\t-1\t12")], "fail", "motions.tsv:2: start: must be >= 0")
case("manifest-end-before-start", "manifest", [R("\t0\t12", "\t5\t3")], "fail", "motions.tsv:2: end: must be greater than start (5)")
case("manifest-start-float", "manifest", [R("\t0\t12", "\t0.5\t12")], "fail", "motions.tsv:2: start: '0.5' is not an integer frame index")
case("manifest-end-huge", "manifest", [R("\t0\t12", "\t0\t99999999999999999999")], "fail", "motions.tsv:2: end:")
case("manifest-duplicate-amc", "manifest", [R("run\tb.amc\tskeleton.asf\t2\t12", "run\ta.amc\tskeleton.asf\t0\t12")], "fail", "motions.tsv:3: start: the same window of 'a.amc' is already on line 2")
case("manifest-two-windows-of-one-file", "manifest", [R("run\tb.amc", "run\ta.amc")], "accept-different")
case("manifest-same-name-other-folder", "manifest", [R("run\tb.amc", "run\tother/a.amc")], "fail", "motions.tsv:3: amc: file not found: ", npm=False)
case("manifest-nul-in-path", "manifest", [R("a.amc", "a.amc\\x00x")], "fail", "motions.tsv:2: column 11: contains a NUL byte")
case("manifest-header-only", "manifest", [{"op": "set", "text": "label\tamc\tasf\tstart\tend\n"}], "fail", "motions.tsv:1: row: the manifest lists no motions")
case("manifest-comment-rows", "manifest", [R("walk\t", "# a note\nwalk\t")], "accept")
case("manifest-label-spaces", "manifest", [R("walk\t", "slow walk\t")], "accept-different")
case("manifest-missing-file", "manifest", [R("b.amc", "c.amc")], "fail", "motions.tsv:3: amc: file not found: ", npm=False)
case("manifest-folder-as-file", "manifest", [R("skeleton.asf\t2", "sub\t2")], "fail", "sub: is a folder (expected a file)", npm=False)
case("manifest-crlf-trailing-tab", "manifest", [{"op": "suffix-lines", "text": "\t"}, {"op": "eol", "text": "\r\n"}], "accept")
case("manifest-amc-in-asf-column", "manifest", [R("walk\ta.amc\tskeleton.asf", "walk\ta.amc\tb.amc")], "fail",
     "motions.tsv:2: asf: 'b.amc' is a motion (AMC); this column takes the skeleton, the .asf file")

# Curve CSV
case("curve-header", "curve", [{"op": "prepend", "text": "s,R11,R12,R13,R21,R22,R23,R31,R32,R33,S11,S12,S13,S21,S22,S23,S31,S32,S33\n"}], "accept")
case("curve-header-after-bom", "curve", [{"op": "prepend", "text": "\\xEF\\xBB\\xBFs,R11,R12,R13,R21,R22,R23,R31,R32,R33,S11,S12,S13,S21,S22,S23,S31,S32,S33\n"}], "accept")
case("curve-first-row-typo", "curve", [{"op": "line", "line": 2, "text": "0..0,1,0,0,0,1,0,0,0,1,1,0,0,0,1,0,0,0,1"}], "fail", "a.csv:2: column 1: '0..0' is not a number")
case("curve-nan-first-row", "curve", [{"op": "line", "line": 2, "text": "nan,1,0,0,0,1,0,0,0,1,1,0,0,0,1,0,0,0,1"}], "fail", "a.csv:2: column 1: 'nan' is not finite")
case("curve-semicolons", "curve", [R(",", ";", True)], "accept")
case("curve-tabs", "curve", [R(",", "\t", True)], "accept")
case("curve-spaces", "curve", [R(",", " ", True)], "accept")
case("curve-comma-space", "curve", [R(",", ", ", True)], "accept")
case("curve-six-digits", "curve", [{"op": "round", "digits": 6}], "accept", tol=1e-4)
case("curve-five-digits", "curve", [{"op": "round", "digits": 5}], "accept", tol=1e-3)
case("curve-three-digits", "curve", [{"op": "round", "digits": 3}], "fail", "rotation is not orthogonal")
case("curve-s-shifted", "curve", [{"op": "map-s", "scale": 120, "shift": 1000}], "accept", tol=1e-12)
case("curve-s-huge-range", "curve", [{"op": "map-s", "scale": 5e307, "shift": -5e307}], "accept", tol=1e-12)
case("curve-s-repeated", "curve", [{"op": "map-s-line", "line": 3, "value": "0"}], "fail", "a.csv:3: column 1: s = 0 after s = 0 on line 2 (expected s strictly increasing)")
case("curve-s-decreasing", "curve", [{"op": "map-s-line", "line": 4, "value": "0.01"}], "fail", "a.csv:4: column 1: s = 0.01 after s = ")
case("curve-s-collapse", "curve", [{"op": "map-s-line", "line": 3, "value": "1e-300"}, {"op": "map-s-line", "line": 16, "value": "1e300"}], "fail", "is too close to s = 0")
case("curve-missing-column", "curve", [{"op": "drop-last-field", "line": 5}], "fail", "a.csv:5: row: has 18 fields (expected 19 like the first data row)")
case("curve-extra-column", "curve", [{"op": "suffix-line", "line": 5, "text": ",1"}], "fail", "a.csv:5: row: has 20 fields (expected 19 like the first data row)")
case("curve-wrong-columns", "curve", [{"op": "drop-last-field-all"}], "fail", "a.csv:2: row: has 18 columns (expected s and then 9 per SO(3) factor: 10, 19, ... columns; is --group right?)")
case("curve-one-row", "curve", [{"op": "truncate-lines", "keep-lines": 2}], "fail", "a.csv: has 1 sample rows (expected at least 2 for a curve)")
case("curve-reflection", "curve", [{"op": "negate-row-rotation", "line": 6}], "fail", "a.csv:6: sample 4: factor 0: rotation has determinant <= 0 (a reflection)")
case("curve-text-field", "curve", [{"op": "field", "line": 7, "field": 3, "text": "abc"}], "fail", "a.csv:7: column 3: 'abc' is not a number (expected a decimal number such as -1.25e-3)")
case("curve-hex-field", "curve", [{"op": "field", "line": 7, "field": 3, "text": "0x1p-2"}], "fail", "a.csv:7: column 3: '0x1p-2' is not a number")
case("curve-inf-field", "curve", [{"op": "field", "line": 7, "field": 3, "text": "inf"}], "fail", "a.csv:7: column 3: 'inf' is not finite")
case("curve-overflow-field", "curve", [{"op": "field", "line": 7, "field": 3, "text": "1e400"}], "fail", "a.csv:7: column 3: '1e400' is not finite")
case("curve-control-byte", "curve", [{"op": "field", "line": 7, "field": 3, "text": "1\\x07"}], "fail", "a.csv:7: column 3: '1\\x07' is not a number")
case("curve-denormal-entry", "curve", [{"op": "field", "line": 7, "field": 3, "text": "4e-320"}], "fail", "a.csv:7: sample 5")
case("curve-se3-group", "curve", [{"op": "group", "group": "se3"}], "fail", "has 19 columns (expected s and then 12 per SE(3) factor")

json.dump({"files": files, "cases": C}, open(__file__.replace("cases.py", "table.json"), "w"), indent=1)
print(len(C), "cases")
