"""Every figure's text prints at 8 pt or more: no figure script asks for a font under 8 pt, and the paper
includes each figure at no less than its natural width (the `width` the script sets, else style.gp's), so
nothing is shrunk. The text width comes from paper.tex's geometry (a4paper, margin M).
    check_print_size.py ROOT      (ROOT has figures/*.gp and paper/)
One line per problem; exit 1 if any, 0 when every figure passes."""
import glob
import os
import re
import sys

MIN_PT = 8
A4_WIDTH_CM = 21.0
CM_PER_IN = 2.54


def natural_width(script, default):
    m = re.search(r"^\s*width\s*=\s*([0-9.]+)", open(script, encoding="utf-8").read(), re.M)
    return float(m.group(1)) if m else default


def main(root):
    problems = []
    style = os.path.join(root, "figures", "style.gp")
    default = float(re.search(r'exists\("width"\)\)\s*width\s*=\s*([0-9.]+)', open(style, encoding="utf-8").read()).group(1))
    for gp in sorted(glob.glob(os.path.join(root, "figures", "*.gp"))):
        for n, line in enumerate(open(gp, encoding="utf-8"), 1):
            for size in re.findall(r"""font\s+["'][^"',]*,\s*([0-9.]+)["']""", line):
                if float(size) < MIN_PT:
                    problems.append(f"{os.path.relpath(gp, root)}:{n}: font of {size} pt (under {MIN_PT})")
    paper = open(os.path.join(root, "paper", "paper.tex"), encoding="utf-8").read()
    m = re.search(r"\\usepackage\[a4paper,\s*margin=([0-9.]+)cm\]\{geometry\}", paper)
    if not m:
        problems.append("paper/paper.tex: no a4paper geometry with one margin in cm: cannot tell the text width")
    else:
        text_in = (A4_WIDTH_CM - 2 * float(m.group(1))) / CM_PER_IN
        for tex in sorted(glob.glob(os.path.join(root, "paper", "sections", "*.tex"))):
            for fig, frac in re.findall(r"\\gpfigure\{([A-Za-z0-9_]+)\}\{([0-9.]+)\}", open(tex, encoding="utf-8").read()):
                script = os.path.join(root, "figures", fig + ".gp")
                if not os.path.isfile(script):
                    problems.append(f"{os.path.relpath(tex, root)}: {fig}: no figures/{fig}.gp")
                    continue
                w = natural_width(script, default)
                printed = float(frac) * text_in
                if printed < w - 1e-9:
                    problems.append(f"{os.path.relpath(tex, root)}: {fig} is {w:g} in wide, printed at {printed:.2f} in "
                                    f"({frac} of {text_in:.2f} in): its {MIN_PT} pt text prints at {MIN_PT * printed / w:.1f} pt")
    for p in problems:
        print(p)
    if not problems:
        print(f"ok: every figure prints its text at {MIN_PT} pt or more")
    return 1 if problems else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("granpack check_print_size: usage: check_print_size.py ROOT", file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
