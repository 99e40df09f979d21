#!/usr/bin/python3
"""Soak: one `o4a navigate eval` of many episodes, with its resident memory read at each
progress line, so that growth over the run (a leak per episode) shows. Passes when the RSS at
the end is within 5 % of the RSS once the first 1,000 episodes are done.

usage: bench/soak.py O4A BUNDLE DATASET OUT_DIR [EPISODES_PER_BIN] [MAX_STEPS]
       (defaults: 2,500 a bin, i.e. 10,000 episodes; 60 steps an episode)
"""
import os
import re
import subprocess
import sys

o4a, bundle, data, out = sys.argv[1:5]
per_bin = int(sys.argv[5]) if len(sys.argv) > 5 else 2500
max_steps = int(sys.argv[6]) if len(sys.argv) > 6 else 60
os.makedirs(out, exist_ok=True)


def rss_mib(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


cmd = [o4a, "navigate", "eval", "--bundle", bundle, "--map", "apartment", "--data", data, "--methods", "o4a",
       "--episodes-per-bin", str(per_bin), "--max-steps", str(max_steps), "--no-trace", "--out", out]
proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
samples = []  # (episodes done, RSS MiB)
for line in proc.stderr:
    m = re.search(r"(\d+)/(\d+)", line)
    if m and proc.poll() is None:
        try:
            samples.append((int(m.group(1)), rss_mib(proc.pid)))
        except FileNotFoundError:
            break
if proc.wait() != 0:
    sys.exit(f"navigate eval failed (exit {proc.returncode})")
after_1000 = next((r for done, r in samples if done >= 1000), None)
if after_1000 is None or len(samples) < 2:
    sys.exit(f"too few progress samples to judge ({len(samples)})")
end = samples[-1][1]
print(f"episodes {4 * per_bin}, RSS after 1,000: {after_1000:.1f} MiB, at {samples[-1][0]}: {end:.1f} MiB, "
      f"growth {100 * (end / after_1000 - 1):+.2f} %, peak {max(r for _, r in samples):.1f} MiB")
sys.exit(0 if end <= 1.05 * after_1000 else 1)
