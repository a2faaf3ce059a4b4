"""Long runs killed at any moment and resumed (issue 13, docs/hardening.md).

`generate --count`, `agree --oracle-dir` and `oracle` are started on small
piles, killed by SIGKILL or stopped by SIGINT at points drawn from fixed seeds
(fractions of the time an uninterrupted run took), then run again. Whatever the
kill point: what is left is whole (every file listed in the index is byte for
byte the uninterrupted run's, the index is valid JSON listing only such files),
a stopped run exits 130 and leaves no temporary, and the resumed run ends with
the same files, byte for byte, as the uninterrupted one and no temporary.
"""
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

BINARY = os.environ.get("UNPILE_BINARY", str(Path(__file__).resolve().parents[2] / "build" / "bin" / "unpile"))
# Small piles on a floor, short oracle runs: each uninterrupted run takes seconds.
PILES = ("--count", 6, "--objects", 14, "--container", "floor", "--seed", 11, "--threads", 2)
ORACLE = ("--duration", 0.8, "--threads", 2)
ONE_PILE = ("--runs", 3)  # the oracle of one pile: a majority of three runs, long enough to be stopped in
TEMPORARY = re.compile(r"(^|/)\.[^/]+\.unpile-tmp\.\d+$")  # writeText's .NAME.unpile-tmp.PID
# (signal, seed of the kill time): two SIGINTs and three SIGKILLs per command, at
# 18 %, 67 % and 24 %, 47 %, 58 % of the uninterrupted run's time.
KILLS = [(signal.SIGINT, 1), (signal.SIGINT, 2), (signal.SIGKILL, 3), (signal.SIGKILL, 5), (signal.SIGKILL, 6)]


def command(*args):
    return [BINARY, *map(str, args)]


def run(*args, cwd):
    r = subprocess.run(command(*args), cwd=cwd, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, f"unpile {' '.join(map(str, args))}: exit {r.returncode}: {r.stderr}"
    return r


def timed(*args, cwd):
    start = time.monotonic()
    run(*args, cwd=cwd)
    return time.monotonic() - start


def killed(args, cwd, sig, seed, full_time, fresh):
    """Runs the command and sends `sig` after a fraction of `full_time` drawn from `seed`.

    When the run ended before the signal (the reference was timed while other tests loaded the
    machine), `fresh()` clears what it wrote and it runs again at half the delay, up to three times.
    """
    delay = random.Random(seed).uniform(0.1, 0.7) * full_time
    for attempt in range(4):
        p = subprocess.Popen(command(*args), cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        time.sleep(delay)
        if p.poll() is None or attempt == 3:
            p.send_signal(sig)
            _, stderr = p.communicate(timeout=300)
            return p.returncode, stderr
        p.communicate(timeout=300)
        fresh()
        delay /= 2


def emptied(folder):
    """A callable that leaves `folder` empty (for killed's fresh start)."""
    def empty():
        shutil.rmtree(folder, ignore_errors=True)
        folder.mkdir()
    return empty


def files(folder):
    """Every file under `folder`: relative path -> bytes."""
    folder = Path(folder)
    return {str(f.relative_to(folder)): f.read_bytes() for f in sorted(folder.rglob("*")) if f.is_file()}


def temporaries(folder):
    return [name for name in files(folder) if TEMPORARY.search(name)]


def check_stopped(rc, stderr, sig, folder):
    """A run that got SIGINT exits 130 with a message and leaves no temporary; a SIGKILLed one is -9."""
    if sig == signal.SIGINT:
        assert rc in (0, 130), f"exit {rc}: {stderr}"
        if rc == 130:
            assert "stopped by SIGINT" in stderr, stderr
        assert temporaries(folder) == [], temporaries(folder)
    else:
        assert rc in (0, -signal.SIGKILL), f"exit {rc}: {stderr}"
    return rc != 0


def check_partial_dataset(folder, reference):
    """What a stopped generate left: a valid index of whole piles, only piles of the reference's bytes."""
    left = files(folder)
    for name, data in left.items():
        if name == "index.json" or TEMPORARY.search(name):
            continue
        assert data == reference[name], f"{name} differs from the uninterrupted run's"
    if "index.json" in left:
        index = json.loads(left["index.json"])
        full = json.loads(reference["index.json"])
        assert index["parameters"] == full["parameters"]
        for entry in index["piles"]:
            assert entry in full["piles"], entry
            assert left[entry["file"]] == reference[entry["file"]]


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The uninterrupted runs: a dataset, agree on it with its oracle reports, one pile's oracle."""
    top = tmp_path_factory.mktemp("reference")
    generate_time = timed("generate", *PILES, "--out-dir", "data", cwd=top)
    # agree's report names each pile as given: every agree run is given the same index path.
    agree_time = timed("agree", top / "data" / "index.json", "--oracle-dir", "oracles", "--out", "agree.json",
                       *ORACLE, cwd=top)
    pile = json.loads((top / "data" / "index.json").read_text())["piles"][0]["file"]
    oracle_time = timed("oracle", f"data/{pile}", "--out", "oracle.json", *ORACLE, *ONE_PILE, cwd=top)
    return {"dir": top, "data": files(top / "data"), "oracles": files(top / "oracles"),
            "agree": (top / "agree.json").read_bytes(), "oracle": (top / "oracle.json").read_bytes(),
            "pile": top / "data" / pile, "generate_time": generate_time, "agree_time": agree_time,
            "oracle_time": oracle_time}


def test_generate_killed_and_resumed(reference, tmp_path):
    stopped = {signal.SIGINT: 0, signal.SIGKILL: 0}
    for sig, seed in KILLS:
        out = tmp_path / f"{sig.name}-{seed}"
        args = ("generate", *PILES, "--out-dir", out)
        rc, stderr = killed(args, tmp_path, sig, seed, reference["generate_time"],
                            lambda: shutil.rmtree(out, ignore_errors=True))
        stopped[sig] += check_stopped(rc, stderr, sig, out)
        check_partial_dataset(out, reference["data"])
        run(*args, "--resume", cwd=tmp_path)
        assert files(out) == reference["data"], f"{sig.name} seed {seed}: the resumed dataset differs"
    assert all(stopped.values()), f"no run was stopped mid-way: {stopped}"


def test_agree_killed_and_resumed_with_its_oracle_dir(reference, tmp_path):
    index = reference["dir"] / "data" / "index.json"
    stopped = {signal.SIGINT: 0, signal.SIGKILL: 0}
    for sig, seed in KILLS:
        work = tmp_path / f"{sig.name}-{seed}"
        work.mkdir()
        args = ("agree", index, "--oracle-dir", "oracles", "--out", "agree.json", *ORACLE)
        rc, stderr = killed(args, work, sig, seed, reference["agree_time"], emptied(work))
        stopped[sig] += check_stopped(rc, stderr, sig, work)
        if rc != 0:
            assert not (work / "agree.json").exists(), "a stopped agree wrote its report"
        for name, data in files(work / "oracles").items() if (work / "oracles").exists() else []:
            if not TEMPORARY.search(name):
                assert data == reference["oracles"][name], f"{name}: a partial or different oracle report"
        run(*args, cwd=work)
        assert (work / "agree.json").read_bytes() == reference["agree"], f"{sig.name} seed {seed}: the report differs"
        assert files(work / "oracles") == reference["oracles"]
        assert temporaries(work) == []
    assert all(stopped.values()), f"no run was stopped mid-way: {stopped}"


def test_oracle_killed_and_run_again(reference, tmp_path):
    stopped = {signal.SIGINT: 0, signal.SIGKILL: 0}
    for sig, seed in KILLS:
        work = tmp_path / f"{sig.name}-{seed}"
        work.mkdir()
        args = ("oracle", reference["pile"], "--out", "oracle.json", *ORACLE, *ONE_PILE)
        rc, stderr = killed(args, work, sig, seed, reference["oracle_time"], emptied(work))
        stopped[sig] += check_stopped(rc, stderr, sig, work)
        if rc != 0:
            assert not (work / "oracle.json").exists(), "a stopped oracle wrote its report"
        run(*args, cwd=work)
        assert files(work) == {"oracle.json": reference["oracle"]}
    assert all(stopped.values()), f"no run was stopped mid-way: {stopped}"


def dead_pid():
    p = subprocess.Popen([sys.executable, "-c", ""])
    p.wait()
    return p.pid


def test_temporaries_of_a_killed_writer_are_removed_those_of_a_running_one_kept(reference, tmp_path):
    # A SIGKILL rarely lands within a write: the leftovers it would make are made by hand,
    # beside whole outputs of an earlier run (so that nothing is simulated again).
    out = tmp_path / "data"
    shutil.copytree(reference["dir"] / "data", out)
    stale = [out / f".index.json.unpile-tmp.{dead_pid()}", out / f".box-000011.json.unpile-tmp.{dead_pid()}"]
    alive = out / f".box-000012.json.unpile-tmp.{os.getpid()}"  # this test's own process is running
    users = out / f"foo.tmp{dead_pid()}"  # the user's own file, only named like an old temporary
    for f in [*stale, alive, users]:
        f.write_text('{"half": ')
    run("generate", *PILES, "--out-dir", out, "--resume", cwd=tmp_path)
    assert not any(f.exists() for f in stale)
    assert alive.exists() and users.exists()
    alive.unlink()
    users.unlink()
    assert files(out) == reference["data"]

    work = tmp_path / "agree"
    shutil.copytree(reference["dir"] / "oracles", work / "oracles")
    stale = [work / "oracles" / f".box-000011.oracle.json.unpile-tmp.{dead_pid()}",
             work / f".agree.json.unpile-tmp.{dead_pid()}"]
    kept = work / f".notes.txt.unpile-tmp.{dead_pid()}"  # beside --out but not its temporary: not agree's to remove
    for f in [*stale, kept]:
        f.write_text("half")
    run("agree", reference["dir"] / "data" / "index.json", "--oracle-dir", "oracles", "--out", "agree.json", *ORACLE,
        cwd=work)
    assert not any(f.exists() for f in stale)
    assert kept.exists()
    assert (work / "agree.json").read_bytes() == reference["agree"]
