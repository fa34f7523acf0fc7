#!/usr/bin/env python3
"""Runs a timed command only on an idle machine, and keeps only a run no other load overlapped.

Each attempt first waits until the whole machine has stayed nearly idle (under --idle-share of
all its CPUs busy, by the kernel's counters in /proc/stat) for --settle seconds. It then runs the
command and compares two CPU times over the run: what the whole machine spent busy (counting
time the hypervisor gave to other guests, "steal") and what the command and the children it
waited for used (their rusage, from wait4). The difference is other load; a run with more than
--tolerance CPUs of it on average, or one that failed, is discarded and tried again, up to
--tries attempts. With --ungated it runs the command once, with no wait and no check.

Records: FILE.attempts gets one JSON line for every attempt, {"idle_gate": {...}}; FILE gets the
accepted run's line, then the command's standard output (bench/povray/summarize.py,
bench/peers_table.py and bench/embree/compare_table.py read them). Each attempt's line goes to
standard error too. Exit status 0 when a run was accepted, 1 when none was.

usage: python3 bench/idle_gate.py --out FILE [--settle S] [--tolerance CPUS] [--tries N]
                                  [--idle-share F] [--wait-limit S] [--ungated] -- COMMAND...
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

TICKS_PER_SECOND = os.sysconf("SC_CLK_TCK")
POLL_SECONDS = 0.25


def machine_ticks():
    """(busy, steal, all) CPU ticks of the whole machine since boot, from /proc/stat's "cpu" line.

    Its fields: user nice system idle iowait irq softirq steal guest guest_nice. Guest time is
    already counted in user and nice, so it is left out; idle and iowait are idle."""
    with open("/proc/stat") as stat:
        fields = stat.readline().split()
    if fields[0] != "cpu":
        raise RuntimeError("/proc/stat does not start with the machine's cpu line")
    ticks = [int(value) for value in fields[1:9]]
    ticks += [0] * (8 - len(ticks))  # kernels before 2.6.11 give no steal
    user, nice, system, idle, iowait, irq, softirq, steal = ticks[:8]
    busy = user + nice + system + irq + softirq
    return busy, steal, busy + steal + idle + iowait


def wait_for_idle(settle, idle_share, limit):
    """Seconds waited until the machine had been idle for `settle` seconds, or None when that did
    not happen within `limit` seconds (the run goes ahead; its load check decides)."""
    start = time.monotonic()
    quiet_since = None
    before = machine_ticks()
    while time.monotonic() - start < limit:
        time.sleep(POLL_SECONDS)
        after = machine_ticks()
        elapsed = after[2] - before[2]
        taken = (after[0] - before[0]) + (after[1] - before[1])
        before = after
        now = time.monotonic()
        if elapsed > 0 and taken / elapsed < idle_share:
            quiet_since = now if quiet_since is None else quiet_since
            if now - quiet_since >= settle:
                return now - start
        else:
            quiet_since = None
    return None


def run_measured(command):
    """(exit status, wall seconds, the command's CPU seconds, machine busy seconds, steal seconds,
    stdout, stderr) of one run of `command`."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        busy0, steal0, _ = machine_ticks()
        start = time.monotonic()
        try:
            child = subprocess.Popen(command, stdout=out, stderr=err)
        except OSError as error:
            return 127, 0.0, 0.0, 0.0, 0.0, "", f"idle_gate: cannot run {command[0]}: {error}\n"
        _, status, usage = os.wait4(child.pid, 0)
        child.returncode = os.waitstatus_to_exitcode(status)
        wall = time.monotonic() - start
        busy1, steal1, _ = machine_ticks()
        out.seek(0)
        err.seek(0)
        return (
            child.returncode,
            wall,
            usage.ru_utime + usage.ru_stime,
            (busy1 - busy0) / TICKS_PER_SECOND,
            (steal1 - steal0) / TICKS_PER_SECOND,
            out.read().decode(errors="replace"),
            err.read().decode(errors="replace"),
        )


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", required=True, help="the record file (appended to)")
    parser.add_argument("--settle", type=float, default=3.0, help="idle seconds before each attempt")
    parser.add_argument("--tolerance", type=float, default=0.05, help="other load allowed, CPUs on average")
    parser.add_argument("--tries", type=int, default=8, help="attempts before giving up")
    parser.add_argument("--idle-share", type=float, default=0.03, help="busy share of all CPUs that counts as idle")
    parser.add_argument("--wait-limit", type=float, default=900.0, help="longest wait for an idle machine, s")
    parser.add_argument("--ungated", action="store_true", help="run once, with no wait and no load check")
    parser.add_argument("command", nargs=argparse.REMAINDER, help="-- COMMAND [ARG...]")
    args = parser.parse_args()
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        parser.error("no command given (put it after --)")

    tries = 1 if args.ungated else max(1, args.tries)
    for attempt in range(1, tries + 1):
        waited = 0.0 if args.ungated else wait_for_idle(args.settle, args.idle_share, args.wait_limit)
        status, wall, cpu, busy, steal, stdout, stderr = run_measured(command)
        other = max(0.0, busy + steal - cpu) / wall if wall > 0 else 0.0
        quiet = args.ungated or other <= args.tolerance
        record = {"idle_gate": {
            "cmd": " ".join(command),
            "attempt": attempt,
            "gated": not args.ungated,
            "waited_s": None if waited is None else round(waited, 2),
            "wall_s": round(wall, 4),
            "cpu_s": round(cpu, 4),
            "machine_busy_s": round(busy, 2),
            "steal_s": round(steal, 2),
            "other_cpus": round(other, 3),
            "rc": status,
            "accepted": quiet and status == 0,
        }}
        line = json.dumps(record)
        print(line, file=sys.stderr, flush=True)
        with open(args.out + ".attempts", "a") as attempts:
            attempts.write(line + "\n")
        if record["idle_gate"]["accepted"]:
            with open(args.out, "a") as accepted:
                accepted.write(line + "\n" + stdout)
            return 0
        if status != 0:
            sys.stderr.write(stderr[-2000:])
    return 1


if __name__ == "__main__":
    sys.exit(main())
