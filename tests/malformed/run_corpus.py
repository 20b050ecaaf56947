#!/usr/bin/env python3
"""Runs sphase on every malformed input of this folder and checks how it fails.

Inputs: cases/*.toml (each starts with '# expect: TEXT'), the command lines of arguments.txt,
and a few very long inputs generated here (a 100 kB key, a 1 MB expression, 100,000 nested
parentheses, a 100 kB value, a 100 kB --set). For each input sphase must
  * exit with a non-zero status (and not be killed by a signal),
  * print an error of at most 3 lines and 500 bytes that contains TEXT (the key or file),
  * print no library text (std::filesystem, CLI11, toml++, HDF5, sanitizers),
  * write nothing: a folder given as --output that does not exist is not created, the current
    directory stays empty, and folders holding earlier results stay byte-identical (a case
    file is also run into one of them with --overwrite).
Usage: run_corpus.py SPHASE WORK
"""
import hashlib
import os
import shlex
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
LIBRARY_TEXT = ["filesystem error", "std::", "basic_string", "terminate called", "what()", "toml::", "CLI::",
                "not in range", "1797693", "H5F", "H5D", "H5E", "HDF5-DIAG", "Aborted", "Segmentation", "AddressSanitizer",
                "runtime error", "Run with --help", "RequiredError", "ParseError"]


def snapshot(folder):
    """Names and contents of every file under folder."""
    out = {}
    for root, dirs, files in os.walk(folder):
        for name in files:
            path = os.path.join(root, name)
            with open(path, "rb") as f:
                out[os.path.relpath(path, folder)] = hashlib.sha256(f.read()).hexdigest()
        for name in dirs:
            out[os.path.relpath(os.path.join(root, name), folder) + "/"] = "dir"
    return out


def main():
    sphase, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive")
    base = os.path.join(HERE, "base.toml")
    cwd = os.path.join(work, "cwd")
    os.makedirs(cwd)
    existing, other = os.path.join(work, "existing"), os.path.join(work, "other")
    for folder, extra in ((existing, ["--set", "output.checkpoint_interval=0.005"]), (other, ["--set", "name=other_case"])):
        r = subprocess.run([sphase, "run", base, "--quiet", "-o", folder] + extra, cwd=cwd, env=env,
                           capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"the valid base case failed ({r.returncode}):\n{r.stdout}\n{r.stderr}")
    shutil.rmtree(os.path.join(cwd), ignore_errors=True)
    os.makedirs(cwd)
    kept = {existing: snapshot(existing), other: snapshot(other)}

    afile = os.path.join(work, "a_file")
    with open(afile, "w") as f:
        f.write("not a folder\n")
    loop = os.path.join(work, "loop")
    os.symlink(loop, loop)
    notck = os.path.join(work, "not_a_checkpoint.h5")
    with open(notck, "w") as f:
        f.write("text\n")
    fresh = os.path.join(work, "fresh")
    subst = {"{base}": base, "{existing}": existing, "{other}": other, "{ck}": os.path.join(existing, "checkpoint.h5"),
             "{fresh}": fresh, "{work}": work, "{afile}": afile, "{loop}": loop,
             "{long}": os.path.join(work, "l" * 5000), "{notck}": notck}

    def fill(text):
        for k, v in subst.items():
            text = text.replace(k, v)
        return text

    inputs = []  # (label, expected text, argument lists)
    for name in sorted(os.listdir(os.path.join(HERE, "cases"))):
        path = os.path.join(HERE, "cases", name)
        with open(path, "rb") as f:
            first = f.readline().decode()
        if not first.startswith("# expect: "):
            sys.exit(f"{path}: the first line must be '# expect: TEXT'")
        expect = first[len("# expect: "):].strip().replace("{file}", path)
        inputs.append((name, expect, [["run", path, "--quiet", "-o", existing, "--overwrite"],
                                      ["run", path, "--quiet", "-o", fresh], ["check", path]]))

    with open(base) as f:
        base_text = f.read()
    generated = {
        "long_key": ("k" * 100000 + " = 1\n" + base_text, "kkkkkkkkkk"),
        "long_expression": (base_text.replace('height = "0.5 + 0.1*sin(2*pi*x)"', 'height = "' + "0.5 + " * 170000 + '"'),
                            "region[0].height"),
        "nested_parentheses": (base_text.replace('height = "0.5 + 0.1*sin(2*pi*x)"',
                                                 'height = "' + "(" * 100000 + "0.5" + ")" * 100000 + '"'),
                               "region[0].height"),
        "long_value": (base_text.replace("[particles]\n", '[particles]\nkernel = "' + "w" * 100000 + '"\n'),
                       "particles.kernel"),
        "long_phase_name": (base_text.replace('phase = "oil"', 'phase = "' + "o" * 100000 + '"'), "region[1].phase"),
    }
    for name, (text, expect) in generated.items():
        path = os.path.join(work, name + ".toml")
        with open(path, "w") as f:
            f.write(text)
        inputs.append((name, expect, [["run", path, "--quiet", "-o", existing, "--overwrite"], ["check", path]]))
    inputs.append(("long_set", "time.end", [["run", base, "--set", "time.end=" + "9" * 100000, "-o", fresh]]))

    with open(os.path.join(HERE, "arguments.txt")) as f:
        for n, line in enumerate(f, 1):
            if line.startswith("#") or not line.strip():
                continue
            expect, _, args = line.rstrip("\n").partition("\t")
            inputs.append((f"arguments.txt:{n}", fill(expect), [[fill(a) for a in shlex.split(args)]]))

    failures = []
    for label, expect, runs in inputs:
        for args in runs:
            r = subprocess.run([sphase] + args, cwd=cwd, env=env, capture_output=True, timeout=120)
            err = r.stderr.decode("utf-8", "replace")
            shown = " ".join(a if len(a) < 80 else a[:60] + "..." for a in args)
            problems = []
            if r.returncode == 0:
                problems.append("exit status 0")
            if r.returncode < 0:
                problems.append(f"killed by signal {-r.returncode}")
            lines = [l for l in err.splitlines() if l.strip()]
            if len(lines) > 3 or len(r.stderr) > 500:
                problems.append(f"{len(lines)} lines, {len(r.stderr)} bytes")
            if expect not in err:
                problems.append(f"does not name '{expect[:80]}'")
            for t in LIBRARY_TEXT:
                if t in err:
                    problems.append(f"library text '{t}'")
            if os.path.lexists(fresh):
                problems.append("created " + fresh)
                shutil.rmtree(fresh, ignore_errors=True)
            if os.listdir(cwd):
                problems.append("wrote into the current directory: " + ", ".join(os.listdir(cwd)))
                shutil.rmtree(cwd)
                os.makedirs(cwd)
            for folder, before in kept.items():
                if snapshot(folder) != before:
                    problems.append("changed " + folder)
                    kept[folder] = snapshot(folder)
            if problems:
                failures.append(f"{label}: sphase {shown}: {'; '.join(problems)}\n    {err[:600]!r}")
    count = len(inputs)
    for f in failures:
        print("FAIL", f)
    print(f"{count} malformed inputs, {sum(len(r) for _, _, r in inputs)} runs, {len(failures)} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
