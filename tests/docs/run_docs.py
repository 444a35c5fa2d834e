#!/usr/bin/python3
"""Runs every command of README.md and docs/*.md as written, and typesets every LaTeX snippet.

Usage: run_docs.py ROTVIZ REPO WORK

Each document's ```sh blocks run in order, in a folder of that document's own under WORK,
through bash with `rotviz` on PATH meaning the build's program; a block with a here-document
runs whole, any other line by line. The files a reader is assumed to have (their own scene
fig.json, a mesh bunny.ply, goldens to compare) are made first, from the repository (FIXTURES).
Each ```python block runs whole, where it stands among them, in Debian's interpreter with the
built package on PYTHONPATH (ROTVIZ_PYTHON_DIR); each ```latex block is typeset by pdflatex there, wrapped in an article
whose preamble holds its \\usepackage and \\graphicspath lines (its "..." stands for the rest of
a document). A command fails the test when it exits other than as documented (rotviz diff may
say 1, "different"); `--watch` must still be watching after a few seconds. Left out, each with
its reason printed: README's own two commands (CI runs them), building and installing the Debian
packages (scripts/check-release.sh --packages does, on each release), what needs a tool that is not
installed (GNU parallel, ffmpeg for --video, a LaTeX package), what needs a cluster or machines
of its own (sbatch, kubectl, parallel --sshlogin; ctest slurm.shards runs docs/scheduling.md's
Slurm recipes on a Slurm it starts), nothing else.
"""
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
from pathlib import Path

ROTVIZ, REPO, WORK = (Path(a).resolve() for a in sys.argv[1:4])
DOCUMENTS = [REPO / "README.md"] + sorted((REPO / "docs").glob("*.md"))

# name in the reader's folder -> where the test takes it from (a path in the repository, or a
# rotviz command line that makes it).
FIXTURES = {
    "fig.json": "examples/scenes/tseng.json",
    "tseng.json": "examples/scenes/tseng.json",
    "dubeau.json": "examples/gallery/dubeau_6_3_1.json",
    "wedge.json": "examples/scenes/improper_dark.json",
    "figures.jsonl": None,  # FIGURES below
    "golden.png": ["render", "--size", "160x120", "-o", "golden.png"],
    "actual.png": ["render", "--size", "160x120", "--view", "-118,25", "-o", "actual.png"],
}
# A reader's mesh of their own, as text: a cube in ASCII PLY.
CUBE_PLY = """ply
format ascii 1.0
element vertex 8
property float x
property float y
property float z
element face 6
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
4 0 3 2 1
4 4 5 6 7
4 0 1 5 4
4 1 2 6 5
4 2 3 7 6
4 3 0 4 7
"""
# A reader's list of figures.
FIGURES = """{"scene": "fig.json", "output": "listed.png"}
{"scene": {"rotation": {"axis": [0, 0, 1], "angle": 30}}, "output": "listed.pdf"}
"""
LINKS = ["examples", "tests"]  # read where the docs name them (examples/scenes/…, tests/golden/)


def logical_lines(block):
    lines, current = [], ""
    for raw in block.splitlines():
        current += raw
        if current.endswith("\\"):
            current = current[:-1] + " "
            continue
        if current.strip():
            lines.append(current)
        current = ""
    return lines


def why_left_out(command):
    words = shlex.split(command, comments=True)
    if not words:
        return "a comment"
    if words[0] in ("scripts/demo.sh", "scripts/test.sh"):
        return "README's own command, which CI runs"
    # Building the packages and installing them into the system: scripts/check-release.sh
    # --packages runs these on each release's fresh system.
    plain = words[1:] if words[0] == "sudo" else words
    if plain[0] == "scripts/package.sh" or plain[:2] in (["apt-get", "install"],
                                                         ["apt-get", "remove"]):
        return "installs into the system; scripts/check-release.sh --packages runs it"
    if words[0] in ("sbatch", "srun", "scancel"):
        return "needs a Slurm cluster: ctest slurm.shards runs docs/scheduling.md's on one it starts"
    if words[0] == "kubectl":
        return "needs a Kubernetes cluster"
    if words[0] == "parallel" and ("--sshlogin" in words or "-S" in words):
        return "needs the machines it names"
    if words[0] == "parallel" and shutil.which(words[0]) is None:
        return words[0] + " is not installed"
    if "--video" in words and shutil.which("ffmpeg") is None:
        return "--video needs ffmpeg, which is not installed"
    return None


def run(command, folder, env, results):
    left_out = why_left_out(command)
    if left_out == "a comment":
        return
    if left_out:
        results.append(("skipped", command, left_out))
        return
    words = shlex.split(command, comments=True)
    watching = "--watch" in words
    # In a process group of its own, so that a timeout stops the whole command (bash and what it
    # started), and nothing is left holding the pipes.
    process = subprocess.Popen(["bash", "-c", command], cwd=folder, env=env, text=True,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               start_new_session=True)
    try:
        out, err = process.communicate(timeout=4 if watching else 300)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGTERM)
        process.communicate()
        if watching:
            results.append(("passed", command, "still watching after 4 s"))
        else:
            results.append(("failed", command, "did not finish in 300 s"))
        return
    done = subprocess.CompletedProcess(process.args, process.returncode, out, err)
    allowed = {0, 1} if words[:2] == ["rotviz", "diff"] else {0}
    if watching:
        results.append(("failed", command, "stopped watching: " + done.stderr.strip()))
    elif done.returncode in allowed:
        results.append(("passed", command, ""))
    else:
        results.append(("failed", command,
                        "exit %d: %s" % (done.returncode, (done.stderr or done.stdout).strip())))


def run_python(block, folder, env, results, name):
    """A ```python block, run whole by Debian's interpreter with the built package importable."""
    if "PYTHONPATH" not in env:
        results.append(("skipped", name, "the Python package is not built (ROTVIZ_PYTHON_DIR)"))
        return
    done = subprocess.run(["/usr/bin/python3", "-c", block], cwd=folder, env=env,
                          capture_output=True, text=True, timeout=300)
    if done.returncode == 0:
        results.append(("passed", name, ""))
    else:
        results.append(("failed", name, (done.stderr or done.stdout).strip()[-800:]))


def typeset(snippet, folder, env, results, name):
    preamble = ["\\usepackage{graphicx}"]
    body = []
    for line in snippet.splitlines():
        if line.strip() == "...":
            continue
        if re.match(r"\s*\\(usepackage|graphicspath)", line):
            preamble.append(line)
        else:
            body.append(line)
    for package in re.findall(r"\\usepackage(?:\[[^]]*\])?\{([^}]*)\}", "\n".join(preamble)):
        for one in package.split(","):
            if subprocess.run(["kpsewhich", one.strip() + ".sty"], capture_output=True).returncode:
                results.append(("skipped", name, "LaTeX package " + one.strip() + " is not installed"))
                return
    source = ("\\documentclass{article}\n" + "\n".join(preamble) + "\n\\begin{document}\n" +
              "\n".join(body) + "\n\\end{document}\n")
    (folder / (name + ".tex")).write_text(source)
    done = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", name + ".tex"],
                          cwd=folder, env=env, capture_output=True, text=True, timeout=120)
    if done.returncode == 0:
        results.append(("passed", name, ""))
    else:
        errors = [l for l in done.stdout.splitlines() if l.startswith("!")]
        results.append(("failed", name + " (" + snippet.strip().splitlines()[-1] + ")",
                        "; ".join(errors) or done.stdout[-400:]))


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    bin_folder = WORK / "bin"
    bin_folder.mkdir(parents=True)
    (bin_folder / "rotviz").symlink_to(ROTVIZ)
    # python3 is Debian's, whose numpy and pytest the package uses (another may come first on
    # PATH), and the built package is importable (ROTVIZ_PYTHON_DIR, from the build).
    (bin_folder / "python3").symlink_to("/usr/bin/python3")
    env = dict(os.environ, PATH=str(bin_folder) + os.pathsep + os.environ.get("PATH", ""))
    if os.environ.get("ROTVIZ_PYTHON_DIR"):
        env["PYTHONPATH"] = os.environ["ROTVIZ_PYTHON_DIR"]
    results = []
    for document in DOCUMENTS:
        folder = WORK / document.stem
        folder.mkdir()
        for link in LINKS:
            (folder / link).symlink_to(REPO / link)
        (folder / "build" / "out").parent.mkdir()
        shutil.copytree(REPO / "tests" / "golden", folder / "build" / "out")
        (folder / "bunny.ply").write_text(CUBE_PLY)
        for name, source in FIXTURES.items():
            if source is None:
                (folder / name).write_text(FIGURES)
            elif isinstance(source, list):
                subprocess.run([str(ROTVIZ)] + source, cwd=folder, check=True, capture_output=True)
            else:
                shutil.copy(REPO / source, folder / name)
        text = document.read_text()
        latex = 0
        python = 0
        # In the document's order: a snippet typesets what the commands before it made.
        for language, block in re.findall(r"^```(sh|latex|python)\n(.*?)^```", text,
                                          flags=re.S | re.M):
            if language == "python":
                python += 1
                run_python(block, folder, env, results, "%s-python-%d" % (document.stem, python))
                continue
            if language == "latex":
                latex += 1
                typeset(block, folder, env, results, "%s-latex-%d" % (document.stem, latex))
                continue
            if "#SBATCH" in block and "<<'EOF'" not in block:
                results.append(("skipped", block.strip().splitlines()[-1],
                                "a Slurm batch script: ctest slurm.shards runs "
                                "docs/scheduling.md's on a Slurm it starts"))
                continue
            if "<<'EOF'" in block:
                run(block, folder, env, results)
                continue
            for command in logical_lines(block):
                run(command, folder, env, results)
    for status, what, detail in results:
        if status != "passed" or detail:
            print("%s: %s%s" % (status.upper(), what.strip(), (" -- " + detail) if detail else ""))
    passed = sum(1 for r in results if r[0] == "passed")
    failed = sum(1 for r in results if r[0] == "failed")
    skipped = sum(1 for r in results if r[0] == "skipped")
    print("%d passed, %d failed, %d skipped" % (passed, failed, skipped))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
