#!/usr/bin/env python3
"""The installable product: the Debian package cpack builds (cmake/GncInstall.cmake, cmake/GncPackage.cmake), tried
as its users would (docs/deployment.md, "Installing").

Cases (ctest runs `test_package.py CASE --bin-dir DIR --repo DIR`; `deb` is the fixture the others need):
  deb        cpack builds the .deb into build/test-package; its control data names the run-time libraries
             (dpkg-shlibdeps), the conffiles in /etc/iss-gnc and the maintainer scripts, and it carries the programs,
             the data files, the units, the libraries and their package config.
  relocated  the package unpacked (dpkg-deb -x) under a temporary prefix, not /usr: no program carries a path of the
             source tree; gnc-analyze finds the mission file in <prefix>/share/iss-gnc, with --config before
             $GNC_CONFIG before it; a CMake project outside the tree builds on the libraries with
             find_package(iss-gnc) and computes the orbit's eclipse fraction, checked here against seed eq. 5; the
             unpacked gnc-make-pki makes a PKI, and the unpacked gnc-launch runs the unpacked services with their
             installed defaults (graph, mission file, topology, profiles), which fly an eigenaxis +XVV -> -XVV
             commanded by the unpacked gnc-ground to COMPLETED.
  installed  (root; skipped when iss-gnc is installed here already) `dpkg -i` on this machine: the iss-gnc user, the
             conffiles, the units (systemd-analyze verify, where systemd is installed); the services started as the
             units say -- iss-gnc-pki.service first, then every unit iss-gnc.target wants, in its drop-ins' order,
             each ExecStart with its environment files as User=iss-gnc (no systemd runs in a CI root, so this test
             starts them itself) -- fly the eigenaxis maneuver to COMPLETED, keeping their state in /var/lib/iss-gnc;
             then `dpkg --purge` removes programs, configuration, state and user again.

Standard library only.
"""
import json
import math
import os
import pwd
import re
import shlex
import shutil
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, os.pardir, "graph"))
import graph_harness as g  # noqa: E402
import dds_shm  # noqa: E402  (tests/integration/support, on the path through graph_harness)

g.DOMAINS.update({"deb": 114, "relocated": 115, "installed": 116})
SKIP = 77                       # ctest SKIP_RETURN_CODE
EIGENAXIS_MIN = 30              # the fault tests' +XVV -> -XVV (test_faults.py)
PACKAGE_VERSION = "0.1.0"
PACKAGE_OVERRIDES = ("GNC_CONFIG", "GNC_TOPOLOGY", "GNC_DDS_PROFILES", "GNC_PKI_DIR", "GNC_DISCOVERY_SERVERS")


def run(argv, **kw):
    kw.setdefault("capture_output", True)
    kw.setdefault("text", True)
    kw.setdefault("timeout", 300)
    p = subprocess.run(argv, **kw)
    g.check(p.returncode == 0, f"{' '.join(map(str, argv))} exited {p.returncode}:\n{p.stdout[-2000:]}{p.stderr[-2000:]}")
    return p.stdout


def dpkg(*args):
    """dpkg, waiting (up to 5 min) for a lock that another package manager holds -- e.g. a CI image's unattended
    upgrades at boot -- rather than failing on it."""
    deadline = time.monotonic() + 300
    while True:
        p = subprocess.run(["dpkg", *args], capture_output=True, text=True, timeout=300)
        if p.returncode == 0 or "lock" not in p.stderr or time.monotonic() > deadline:
            return p
        g.log(f"dpkg {' '.join(args)}: {p.stderr.strip().splitlines()[-1]}; trying again in 5 s")
        time.sleep(5)


def deb_path(c):
    return os.path.join(build_dir(c), "test-package", f"iss-gnc_{PACKAGE_VERSION}_amd64.deb")


def build_dir(c):
    return os.path.dirname(c.bin_dir)     # build/bin -> build


def installed_env(c):
    """The case's environment without the overrides a developer's shell may carry: the defaults are under test."""
    return {k: v for k, v in c.env.items() if k not in PACKAGE_OVERRIDES}


# ------------------------------------------------------------------------------------------------------ deb

def case_deb(c):
    out_dir = os.path.dirname(deb_path(c))
    shutil.rmtree(out_dir, ignore_errors=True)
    run(["cpack", "--config", os.path.join(build_dir(c), "CPackConfig.cmake"), "-B", out_dir], timeout=600)
    deb = deb_path(c)
    g.check(os.path.isfile(deb), f"cpack made no {deb}")
    fields = run(["dpkg-deb", "-f", deb])
    depends = re.search(r"^Depends: (.*)$", fields, re.M).group(1)
    g.log(f"Depends: {depends}")
    for lib in ("libfastrtps2.9", "libfastcdr1", "coinor-libipopt1v5", "libsqlite3-0", "libcpp-httplib0.11",
                "libjs-chart.js", "python3", "openssl"):
        g.check(re.search(rf"(^|, ){re.escape(lib)}( |,|$)", depends), f"Depends lacks {lib}: {depends}")
    conffiles = subprocess.run(f"dpkg-deb --ctrl-tarfile {shlex.quote(deb)} | tar -xO ./conffiles", shell=True,
                               capture_output=True, text=True).stdout.split()
    listing = run(["dpkg-deb", "-c", deb])
    files = {line.split()[5].lstrip(".") for line in listing.splitlines()}
    g.check("/etc/iss-gnc/graph.env" in conffiles, f"graph.env is not a conffile: {conffiles}")
    g.check(all(f in files for f in conffiles), f"a conffile is not in the package: {conffiles}")
    graph = json.load(open(os.path.join(c.repo, "deploy", "graph", "default.json")))
    for s in graph["services"]:
        instance = s["executable"][len("gnc-"):]
        g.check(f"/usr/bin/{s['executable']}" in files, f"{s['executable']} is not in the package")
        g.check(f"/etc/iss-gnc/{instance}.env" in conffiles, f"{instance}.env is not a conffile")
    for f in ("/usr/bin/gnc-ground", "/usr/bin/gnc-analyze", "/usr/bin/gnc-launch", "/usr/bin/gnc-make-pki",
              "/usr/share/iss-gnc/config/iss.json", "/usr/share/iss-gnc/dds/profiles.xml",
              "/usr/share/iss-gnc/graph/topology.json", "/usr/share/iss-gnc/console/web/index.html",
              "/usr/lib/systemd/system/iss-gnc@.service", "/usr/lib/systemd/system/iss-gnc.target",
              "/usr/lib/systemd/system/iss-gnc-pki.service", "/usr/lib/cmake/iss-gnc/iss-gnc-config.cmake",
              "/usr/include/iss-gnc/ephemeris/geometry.hpp", "/usr/lib/libgnc_ephemeris.a",
              "/usr/share/doc/iss-gnc/deployment.md"):
        g.check(f in files, f"{f} is not in the package")
    scripts = run(["dpkg-deb", "-I", deb])
    for s in ("postinst", "prerm", "postrm"):
        g.check(re.search(rf"^ +\d+ bytes, +\d+ lines +\* +{s} ", scripts, re.M), f"no executable {s} in the package")
    g.log(f"{deb}: {os.path.getsize(deb) / 1e6:.1f} MB, {len(files)} entries, {len(conffiles)} conffiles")


# ------------------------------------------------------------------------------------------------ relocated

def is_elf(path):
    with open(path, "rb") as f:
        return f.read(4) == b"\x7fELF"


def check_config_search(c, bindir, share, env):
    """gnc-analyze config: the installed file by default, $GNC_CONFIG before it, --config before both."""
    analyze = os.path.join(bindir, "gnc-analyze")

    def loaded(extra_env=None, *args):
        doc = json.loads(run([analyze, *args, "config"], env=dict(env, **(extra_env or {}))))
        return os.path.realpath(doc["source"]), doc["orbit"]["altitude_km"]

    default = os.path.join(share, "config", "iss.json")
    source, altitude = loaded()
    g.check(source == os.path.realpath(default), f"gnc-analyze read {source}, expected the installed {default}")
    base = json.load(open(default))
    alternates = []
    for km in (431.0, 447.0):
        doc = dict(base, orbit=dict(base["orbit"], altitude_km=km))
        path = os.path.join(c.tmp, f"iss-{km:.0f}.json")
        with open(path, "w") as f:
            json.dump(doc, f)
        alternates.append((path, km))
    (env_file, env_km), (opt_file, opt_km) = alternates
    g.check(loaded({"GNC_CONFIG": env_file}) == (os.path.realpath(env_file), env_km), "$GNC_CONFIG was not taken")
    g.check(loaded({"GNC_CONFIG": env_file}, "--config", opt_file) == (os.path.realpath(opt_file), opt_km),
            "--config was not taken before $GNC_CONFIG")
    g.log(f"config: {source} by default (altitude {altitude} km); $GNC_CONFIG, then --config, taken first")
    return base


def check_consumer(c, usr, config):
    """A CMake project outside the tree, on the unpacked libraries: the eclipse fraction against seed eq. 5."""
    src, build = os.path.join(HERE, "consumer"), os.path.join(c.tmp, "consumer")
    run(["cmake", "-S", src, "-B", build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release", f"-DCMAKE_PREFIX_PATH={usr}"])
    run(["cmake", "--build", build], timeout=600)
    betas = (0.0, 30.0, 60.0, 75.0)
    doc = json.loads(run([os.path.join(build, "eclipse_fraction"), os.path.join(usr, "share", "iss-gnc", "config",
                                                                             "iss.json"), *map(str, betas)]))
    r = config["earth"]["radius_km"] * 1e3
    h = config["orbit"]["altitude_km"] * 1e3
    beta_star = math.asin(r / (r + h))                                   # seed eq. 6
    g.check(abs(doc["beta_star_rad"] - beta_star) < 1e-12, f"beta* {doc['beta_star_rad']} != {beta_star}")
    for row in doc["fractions"]:
        b = math.radians(row["beta_deg"])
        expected = (math.acos(math.sqrt(h * h + 2 * r * h) / ((r + h) * math.cos(b))) / math.pi
                    if abs(b) < beta_star else 0.0)                       # seed eq. 5
        g.check(abs(row["eclipse_fraction"] - expected) < 1e-12,
                f"eclipse fraction at beta {row['beta_deg']}: {row['eclipse_fraction']} != {expected}")
    g.log(f"consumer on find_package(iss-gnc): beta* {math.degrees(beta_star):.3f} deg, eclipse fractions "
          + ", ".join(f"{r['eclipse_fraction']:.4f}" for r in doc["fractions"]) + " match seed eq. 5")


def fly_eigenaxis(c, w):
    """+XVV -> -XVV by eigenaxis from now in EIGENAXIS_MIN, to COMPLETED at -XVV within 0.5 deg."""
    w.wait_sim_time(5.0, 120)
    cmd = c.new_id("eig")
    rc, _ = c.command(w, ["maneuver", "--to", "-XVV", "--algorithm", "eigenaxis", "--duration-min",
                          str(EIGENAXIS_MIN), "--start", "now", "--accept-ssv"], cmd, timeout_s=60)
    g.check(rc == 0, f"maneuver exited {rc}, expected 0 (accepted)")
    plan = w.wait_plan(cmd, 60)
    done = w.wait_end(cmd, 400)
    g.check(done["state"] == "COMPLETED", f"the maneuver ended {done['state']}: {done.get('reason')}")
    g.check_lifecycle(w.acks(cmd), cmd)
    end = w.wait("attitude after the end", lambda ev: next(
        (e for e in ev if e.get("event") == "attitude" and e["t_s"] >= plan["start_t_s"] + plan["duration_s"]),
        None), 60)
    err = g.angle_deg(g.quat_from_ypr(end["yaw_deg"], end["pitch_deg"], end["roll_deg"]), g.quat_from_ypr(180, 0, 0))
    g.check(err <= 0.5, f"final attitude {err:.3f} deg from -XVV (limit 0.5)")
    g.log(f"eigenaxis +XVV -> -XVV COMPLETED at t={done['t_s']} s, {err:.3f} deg from -XVV")


def case_relocated(c):
    deb = deb_path(c)
    g.check(os.path.isfile(deb), f"no {deb}: the package.deb fixture did not run")
    root = os.path.join(c.tmp, "unpacked")
    run(["dpkg-deb", "-x", deb, root])
    usr = os.path.join(root, "usr")
    bindir, share = os.path.join(usr, "bin"), os.path.join(usr, "share", "iss-gnc")
    tree = os.path.realpath(c.repo).encode()
    programs = [os.path.join(bindir, p) for p in sorted(os.listdir(bindir))]
    for p in programs:
        if is_elf(p):
            with open(p, "rb") as f:
                g.check(tree not in f.read(), f"{p} carries the source tree's path {tree.decode()}")
    g.log(f"{len(programs)} programs, none with a path of {tree.decode()} in it")
    env = installed_env(c)
    config = check_config_search(c, bindir, share, env)
    check_consumer(c, usr, config)

    pki = os.path.join(c.tmp, "pki")
    run([os.path.join(bindir, "gnc-make-pki"), pki], env=env)
    g.check(os.path.isfile(os.path.join(pki, "gnc-ephemeris", "permissions.p7s")), "gnc-make-pki made no PKI")
    c.env = dict(env, GNC_PKI_DIR=pki)
    c.bin_dir, c.ground_exe = bindir, os.path.join(bindir, "gnc-ground")
    c.launcher_exe, c.graph_file = os.path.join(bindir, "gnc-launch"), os.path.join(share, "graph", "default.json")
    w = c.watch()
    c.start_graph()
    said = re.search(r"graph (\S+), config (\S+)", c.launcher_output())
    g.check(said and said.group(2) == os.path.join(share, "config", "iss.json"),
            f"the unpacked launcher did not default to the unpacked mission file: {said and said.group(0)}")
    fly_eigenaxis(c, w)
    c.stop_graph()


# ------------------------------------------------------------------------------------------------ installed

UNIT_DIR = "/usr/lib/systemd/system"
STATE_DIR = "/var/lib/iss-gnc"
LOG_NAMES = {"record": "recorder"}      # the harness reads the recorder's log by its graph name


def unit_settings(unit):
    """A unit's settings, key -> values in order: its file (the template's, for an instance like
    iss-gnc@ephemeris.service) and then its drop-ins (<unit>.d/*.conf), as systemd reads them."""
    template = re.sub(r"@[^.]+\.", "@.", unit)
    paths = [os.path.join(UNIT_DIR, template)]
    drop_ins = os.path.join(UNIT_DIR, unit + ".d")
    if os.path.isdir(drop_ins):
        paths += sorted(os.path.join(drop_ins, f) for f in os.listdir(drop_ins) if f.endswith(".conf"))
    settings = {}
    for p in paths:
        with open(p) as f:
            for line in f:
                line = line.strip()
                if line and not line.startswith(("#", ";", "[")) and "=" in line:
                    key, value = line.split("=", 1)
                    settings.setdefault(key.strip(), []).append(value.strip())
    return settings


def environment_file(path):
    env = {}
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line and not line.startswith("#") and "=" in line:
                key, value = line.split("=", 1)
                env[key.strip()] = value.strip().strip('"')
    return env


def exec_argv(exec_start, instance, env):
    """systemd's ExecStart expansion: %i, ${VAR} as one word, $VAR split at whitespace."""
    argv = []
    for word in exec_start.replace("%i", instance).split():
        if m := re.fullmatch(r"\$\{(\w+)\}", word):
            argv.append(env.get(m.group(1), ""))
        elif m := re.fullmatch(r"\$(\w+)", word):
            argv += env.get(m.group(1), "").split()
        else:
            argv.append(word)
    return argv


class UnitRunner:
    """Starts units as systemd would here: the template with its instance, its EnvironmentFile=s, User=, the
    StateDirectory= made and owned by that user, a clean environment. Each process's output goes to
    <log dir>/<name>.log and carries the case's marker, so the harness's cleanup finds it whatever happens."""

    def __init__(self, c):
        self.c, self.procs = c, {}
        os.makedirs(c.log_dir, exist_ok=True)

    def command(self, unit, instance=""):
        s = unit_settings(unit.replace("@.", f"@{instance}.") if instance else unit)
        env = {"PATH": "/usr/bin:/bin", "LANG": "C.UTF-8", g.MARKER_VAR: self.c.marker}
        for path in s.get("EnvironmentFile", []):
            path = path.replace("%i", instance)
            if path.startswith("-") and not os.path.exists(path[1:]):
                continue
            env.update(environment_file(path.lstrip("-")))
        user = s["User"][0]
        entry = pwd.getpwnam(user)
        for d in s.get("StateDirectory", []):
            path = os.path.join("/var/lib", d)
            os.makedirs(path, exist_ok=True)
            os.chown(path, entry.pw_uid, entry.pw_gid)
            os.chmod(path, int(s.get("StateDirectoryMode", ["0755"])[0], 8))
        env.update(HOME=entry.pw_dir, USER=user)
        argv = exec_argv(s["ExecStart"][0], instance, env)
        return ["setpriv", f"--reuid={user}", f"--regid={user}", "--init-groups", "--", *argv], env, s

    def run_oneshot(self, unit):
        argv, env, _ = self.command(unit)
        run(argv, env=env, timeout=120)

    def start(self, instance):
        argv, env, settings = self.command("iss-gnc@.service", instance)
        log_path = os.path.join(self.c.log_dir, f"{LOG_NAMES.get(instance, instance)}.log")
        with open(log_path, "wb") as out:
            self.procs[instance] = subprocess.Popen(argv, env=env, stdin=subprocess.DEVNULL, stdout=out,
                                                    stderr=subprocess.STDOUT, start_new_session=True)
        return settings

    def stop_all(self):
        """SIGTERM (systemd's KillSignal), every service must exit 0 within TimeoutStopSec."""
        for p in self.procs.values():
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        codes = {}
        for name, p in self.procs.items():
            try:
                codes[name] = p.wait(10)
            except subprocess.TimeoutExpired:
                p.kill()
                codes[name] = "SIGKILLed after 10 s"
        return codes


def target_instances():
    wants = unit_settings("iss-gnc.target")["Wants"][0].split()
    instances = [re.fullmatch(r"iss-gnc@(.+)\.service", u).group(1) for u in wants]
    after = {i: [re.fullmatch(r"iss-gnc@(.+)\.service", u).group(1) for u in
                 " ".join(unit_settings(f"iss-gnc@{i}.service").get("After", [])).split()
                 if u.startswith("iss-gnc@")] for i in instances}
    ordered = []
    while len(ordered) < len(instances):
        ready = [i for i in instances if i not in ordered and all(a in ordered for a in after[i])]
        g.check(ready, f"the units' After= order has a cycle: {after}")
        ordered += ready
    return ordered, after


def set_env_value(path, key, value):
    text = open(path).read()
    text, n = re.subn(rf"^{key}=.*$", f"{key}={value}", text, flags=re.M)
    g.check(n == 1, f"{path}: no {key}= line")
    with open(path, "w") as f:
        f.write(text)


def verify_units(instances):
    analyze = shutil.which("systemd-analyze")
    if not analyze:
        g.log("systemd-analyze is not installed here (no systemd in this root): the units are checked by running them")
        return
    units = [os.path.join(UNIT_DIR, u) for u in ("iss-gnc.target", "iss-gnc-pki.service")]
    units += [os.path.join(UNIT_DIR, f"iss-gnc@{i}.service") for i in instances]
    p = subprocess.run([analyze, "verify", *units], capture_output=True, text=True, timeout=120)
    ours = [l for l in (p.stdout + p.stderr).splitlines() if "iss-gnc" in l]
    g.check(p.returncode == 0 and not ours, f"systemd-analyze verify: exit {p.returncode}:\n" + "\n".join(ours))
    g.log(f"systemd-analyze verify: {len(units)} units clean")


def case_installed(c):
    deb = deb_path(c)
    g.check(os.path.isfile(deb), f"no {deb}: the package.deb fixture did not run")
    runner = None
    try:
        p = dpkg("-i", deb)
        g.check(p.returncode == 0, f"dpkg -i exited {p.returncode}:\n{p.stdout[-2000:]}{p.stderr[-2000:]}")
        entry = pwd.getpwnam("iss-gnc")
        g.log(f"dpkg -i: installed; user iss-gnc uid {entry.pw_uid}, home {entry.pw_dir}")
        conffiles = run(["dpkg-query", "-W", "-f=${Conffiles}", "iss-gnc"])
        g.check("/etc/iss-gnc/graph.env" in conffiles, f"dpkg does not list graph.env as a conffile: {conffiles}")
        env = installed_env(c)
        check_config_search(c, "/usr/bin", "/usr/share/iss-gnc", env)
        instances, after = target_instances()
        verify_units(instances)
        # The operator's edits: a private domain, and the clock in lockstep time as fast as the services go instead
        # of the installed real time (a 30-min maneuver in well under a minute of wall time).
        set_env_value("/etc/iss-gnc/graph.env", "GNC_DOMAIN", str(c.domain))
        eph = "/etc/iss-gnc/ephemeris.env"
        set_env_value(eph, "GNC_ARGS", '"' + environment_file(eph)["GNC_ARGS"].replace("--time-scale 1",
                                                                                       "--time-scale 0") + '"')
        runner = UnitRunner(c)
        runner.run_oneshot("iss-gnc-pki.service")
        pki = environment_file("/etc/iss-gnc/graph.env")["GNC_PKI_DIR"]
        g.check(os.stat(pki).st_uid == entry.pw_uid, f"{pki} is not owned by iss-gnc")
        c.env = dict(env, GNC_PKI_DIR=pki)
        c.bin_dir, c.ground_exe = "/usr/bin", "/usr/bin/gnc-ground"
        w = c.watch()
        for i in instances:
            runner.start(i)
            time.sleep(0.3 if not after[i] else 1.0)
        g.log(f"started as the units say, in order: {', '.join(instances)}")
        for i, p in runner.procs.items():
            uid = int(re.search(r"^Uid:\s+(\d+)", open(f"/proc/{p.pid}/status").read(), re.M).group(1)) \
                if p.poll() is None else None
            g.check(uid == entry.pw_uid, f"gnc-{i} is not running as iss-gnc (uid {uid}, exit {p.poll()})")
        fly_eigenaxis(c, w)
        for wt in c.watches:
            wt.stop()
        codes = runner.stop_all()
        g.check(all(code == 0 for code in codes.values()), f"a service did not stop cleanly on SIGTERM: {codes}")
        kept = sorted(os.listdir(STATE_DIR))
        for svc in ("gnc-ephemeris", "gnc-actuator-sim", "gnc-thermal-monitor", "gnc-attitude-planner"):
            g.check(any(k.startswith(f"{svc}.checkpoint") for k in kept), f"no checkpoint of {svc} in {STATE_DIR}: {kept}")
        g.check("recording.db3" in kept, f"no flight recording in {STATE_DIR}: {kept}")
        g.log(f"stopped cleanly; {STATE_DIR}: {', '.join(kept)}")
    finally:
        if runner is not None:
            runner.stop_all()
        purge = dpkg("--purge", "iss-gnc")
        dds_shm.sweep_domain(c.domain)   # the units' services ran outside the launcher, which sweeps it
    g.check(purge.returncode == 0, f"dpkg --purge exited {purge.returncode}: {purge.stderr}")
    for path in ("/usr/bin/gnc-ephemeris", "/usr/share/iss-gnc", "/etc/iss-gnc", STATE_DIR,
                 "/usr/lib/systemd/system/iss-gnc@.service"):
        g.check(not os.path.exists(path), f"{path} is still there after dpkg --purge")
    g.check(subprocess.run(["getent", "passwd", "iss-gnc"], capture_output=True).returncode != 0,
            "the iss-gnc user is still there after dpkg --purge")
    g.log("dpkg --purge: programs, configuration, state and user removed")


CASES = {"deb": case_deb, "relocated": case_relocated, "installed": case_installed}


def why_skipped(case):
    """Checked before the case starts, so that a skip is not reported as a failure."""
    if case != "installed":
        return None
    if os.geteuid() != 0:
        return "dpkg -i needs root"
    status = subprocess.run(["dpkg-query", "-W", "-f=${Status}", "iss-gnc"], capture_output=True, text=True).stdout
    if status.startswith("install ok"):
        return "iss-gnc is installed on this machine already: this test installs and purges it"
    return None


def main():
    case = next((a for a in sys.argv[1:] if a in CASES), None)
    if case and (why := why_skipped(case)):
        g.log(f"{case}: SKIPPED: {why}")
        sys.exit(SKIP)
    g.run_case(CASES, lambda name: 420 if name != "deb" else 240, __doc__)


if __name__ == "__main__":
    main()
