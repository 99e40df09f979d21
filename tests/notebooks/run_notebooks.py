#!/usr/bin/python3
"""Executes every ```bash block of every notebooks_md/*.md in order, on configs/tiny.yaml,
and checks that every figure a notebook shows (![..](path)) was produced.

usage: run_notebooks.py SOURCE_DIR BUILD_DIR WORK_DIR

The blocks run in WORK_DIR, which holds links to the repository's run script, configs,
maps and notebooks, and `build` pointing at BUILD_DIR, so the notebooks' relative paths
(build/o4a, configs/..., runs/...) work wherever the build lives.
"""
import os
import re
import shutil
import subprocess
import sys
import time

source, build, work = (os.path.abspath(p) for p in sys.argv[1:4])
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
for name in ("run", "configs", "maps", "notebooks_md", "examples", "ros"):
    os.symlink(os.path.join(source, name), os.path.join(work, name))
os.symlink(build, os.path.join(work, "build"))
env = dict(os.environ, O4A_CONFIG="configs/tiny.yaml")
notebooks = sorted(f for f in os.listdir(os.path.join(source, "notebooks_md")) if re.match(r"\d\d_.*\.md$", f))
assert notebooks, "no notebooks found"
failures = []
for nb in notebooks:
    text = open(os.path.join(source, "notebooks_md", nb)).read()
    blocks = re.findall(r"```bash\n(.*?)```", text, re.S)
    start = time.time()
    for k, block in enumerate(blocks):
        res = subprocess.run(["bash", "-euo", "pipefail", "-c", block], cwd=work, env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if res.returncode != 0:
            failures.append(f"{nb}: block {k + 1} failed (exit {res.returncode}):\n{block}\n--- output ---\n{res.stdout[-3000:]}")
            break
    for link in re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text):
        path = os.path.normpath(os.path.join(work, "notebooks_md", link))
        if not os.path.isfile(path) or os.path.getsize(path) == 0:
            failures.append(f"{nb}: the figure {link} was not produced")
    print(f"{nb}: {len(blocks)} blocks in {time.time() - start:.1f} s", flush=True)
if failures:
    print("\n\n".join(failures))
    sys.exit(1)
print("all notebooks ran")
