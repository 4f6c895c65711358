#!/usr/bin/python3
"""Run one packsim simulation for the workflow (the simulate rule calls this).

    run_packsim.py --label LABEL --log LOG [--interval S] -- PACKSIM run SCENE -o OUT.h5 ...

(S: default $FINEPACK_PROGRESS_INTERVAL_S, which the workflow sets from its config
`progress_interval_s`, else 30.)

- packsim's output goes to LOG (as `> LOG 2>&1` did); every S seconds of wall time one line
  on stderr (the terminal Snakemake runs in) says how far the run is: simulated time, % of
  the column's expected fall, steps/s, an estimate of the wall time left that a user can plan
  with, and the time cap separately.
- SIGINT and SIGTERM are passed on to packsim, which writes its checkpoint and exits 4; this
  script exits with packsim's status.
- A finished run is kept as a hard link beside its outputs (OUT.h5.done, OUT.vtp.done, and a
  key of the packsim binary, scene file and arguments): if Snakemake lost track of the job
  (e.g. `kill -INT` to Snakemake's own PID lets the job finish but leaves its outputs marked
  incomplete, and the rerun deletes them), the next run of the same job with the same key
  puts the complete packing back instead of simulating it again from step 0. packsim gives
  the same bits for the same inputs, so this is what a rerun would write; delete OUT.h5.done
  to simulate it again anyway.
"""
import argparse
import hashlib
import os
import re
import signal
import subprocess
import sys
import time

# When runs end, in units of the earliest rest time (the column's fall + one window): "runs
# so far took 1.1-2.5 times that long" (engine/README.md, progress lines). The estimate is a
# range on that ratio, not a bound: a run ends when it is at rest.
END_RATIO_RANGE = (1.1, 2.5)

HEADER = re.compile(r"dt = (?P<dt>\S+) s .*column's fall \+ one window at t = (?P<rest>\S+) s")
PROGRESS = re.compile(r"^packsim: t = (?P<t>\S+) s of (?P<cap>\S+), (?P<steps>\d+) steps, "
                      r"(?P<rate>\S+) steps/s, .*displacement (?P<disp>\S+) x tol, "
                      r"speed (?P<speed>\S+) x tol")
FINAL = re.compile(r"^packsim: (settled|max_time) after ")


def hms(seconds):
    s = int(round(max(seconds, 0.0)))
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}"


def progress_line(label, dt, rest_s, p):
    """One line of progress from packsim's latest progress line (dict of PROGRESS groups)."""
    t, cap, rate = float(p["t"]), float(p["cap"]), float(p["rate"])
    sim_per_wall = rate * dt if dt else 0.0  # simulated seconds per wall second
    text = f"{label}: t = {t:.4g} s"
    if rest_s and t < rest_s:
        text += f" ({100.0 * t / rest_s:.0f} % of the expected fall)"
    elif rest_s:
        text += f" (past the expected fall: {t / rest_s:.2f} × its time)"
    text += f", {rate:,.0f} steps/s"
    if not sim_per_wall:
        return text
    if rest_s:
        lo, hi = (max(k * rest_s - t, 0.0) / sim_per_wall for k in END_RATIO_RANGE)
        if hi > 0:
            text += f", left ≈ {hms(lo)}–{hms(hi)}"
        else:
            text += (f", past the usual end; settling (displacement {p['disp']} x tol, "
                     f"speed {p['speed']} x tol, both must fall below 1)")
    return text + f"; time cap in {hms((cap - t) / sim_per_wall)}"


def output_of(command):
    """OUT.h5 and its .vtp (packsim's vtp_path_for) from packsim's command line."""
    out = command[command.index("-o") + 1]
    return out, (out[:-3] if out.endswith(".h5") else out) + ".vtp"


def run_key(command):
    """What makes a finished run reusable: the binary, the scene file and the arguments."""
    h = hashlib.sha256()
    scene = command[2] if len(command) > 2 else ""
    for path in (command[0], scene):
        with open(path, "rb") as fh:
            for block in iter(lambda: fh.read(1 << 20), b""):
                h.update(block)
    h.update("\0".join(command).encode())
    return h.hexdigest()


def complete(path):
    """An HDF5 packing whose provenance says how it ended (packsim writes it last, by rename)."""
    try:
        import h5py
        with h5py.File(path, "r") as f:
            return "state_hash" in f["/provenance"].attrs and "/particles/position" in f
    except Exception:  # noqa: BLE001 - any unreadable file is simply not reusable
        return False


def reuse(out, vtp, key):
    """Put back a finished run's outputs from their .done links; True if it did."""
    key_file = out + ".done.key"
    try:
        same = open(key_file).read().strip() == key
    except OSError:
        same = False
    if same and os.path.isfile(out + ".done") and os.path.isfile(vtp + ".done") and complete(out + ".done"):
        for path in (out, vtp):
            if os.path.lexists(path):
                os.remove(path)
            os.link(path + ".done", path)
            os.utime(path)  # newer than the inputs, as a fresh output would be
        return True
    for path in (out + ".done", vtp + ".done", key_file):
        if os.path.lexists(path):
            os.remove(path)
    return False


def keep(out, vtp, key):
    """Hard links of the finished outputs, and their key (the key is written last)."""
    for path in (out, vtp):
        if os.path.lexists(path + ".done"):
            os.remove(path + ".done")
        os.link(path, path + ".done")
    with open(out + ".done.key.tmp", "w") as fh:
        fh.write(key + "\n")
    os.replace(out + ".done.key.tmp", out + ".done.key")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--label", required=True, help="how the run is named in progress lines")
    ap.add_argument("--log", required=True, help="packsim's stdout and stderr go here")
    ap.add_argument("--interval", type=float,
                    default=float(os.environ.get("FINEPACK_PROGRESS_INTERVAL_S", 30)),
                    help="seconds between progress lines (default $FINEPACK_PROGRESS_INTERVAL_S or 30)")
    ap.add_argument("command", nargs=argparse.REMAINDER, help="-- PACKSIM run SCENE -o OUT ...")
    a = ap.parse_args(argv)
    command = a.command[1:] if a.command[:1] == ["--"] else a.command
    if len(command) < 3 or command[1] != "run" or "-o" not in command:
        ap.error("expected -- PACKSIM run SCENE -o OUT.h5 [...]")
    out, vtp = output_of(command)
    key = run_key(command)
    if reuse(out, vtp, key):
        msg = (f"{a.label}: reusing the complete packing of an earlier run of this job (same "
               f"packsim binary, scene and arguments): {out}; delete {out}.done to simulate "
               "it again\n")
        with open(a.log, "w") as log:
            log.write(msg)
        sys.stderr.write(msg)
        return 0
    with open(a.log, "wb") as log:
        child = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT)

    def forward(signum, _frame):
        child.send_signal(signum)  # packsim checkpoints and exits 4; a repeat is harmless
    signal.signal(signal.SIGINT, forward)
    signal.signal(signal.SIGTERM, forward)

    dt = rest = None
    latest, final, shown = None, None, False
    last_print = time.monotonic()
    with open(a.log, "r", errors="replace") as log:
        pending = ""
        while True:
            running = child.poll() is None
            pending += log.read()
            *lines, pending = pending.split("\n")
            for line in lines:
                if m := HEADER.search(line):
                    dt, rest = float(m["dt"]), float(m["rest"])
                elif m := PROGRESS.match(line):
                    latest = m.groupdict()
                elif FINAL.match(line):
                    final = line
            now = time.monotonic()
            if latest and (not shown or now - last_print >= a.interval):
                sys.stderr.write(progress_line(a.label, dt, rest, latest) + "\n")
                sys.stderr.flush()
                shown, last_print, latest = True, now, None
            if not running:
                break
            time.sleep(0.5)
    rc = child.wait()
    if rc == 0:
        try:
            keep(out, vtp, key)
        except OSError as err:  # e.g. a file system without hard links: nothing to reuse later
            sys.stderr.write(f"{a.label}: finished run not kept for reuse ({err})\n")
        if final:
            sys.stderr.write(f"{a.label}: {final[len('packsim: '):]}\n")
    return rc if rc >= 0 else 128 - rc


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
