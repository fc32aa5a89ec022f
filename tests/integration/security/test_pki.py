#!/usr/bin/env python3
"""deploy/security/make-pki.sh and make_permissions.py, end to end, in a temporary directory.

Checks: directory and key modes; certificates (EC P-256, ECDSA-SHA256, subjects, verify against their own CA and
not against the other one); governance and permissions signatures (openssl smime -verify against the permissions
CA, content = the generated XML); the governance rules; every identity's permissions against the topology (exactly
its reads and writes; ground-operator = gnc-ground; viewer reads all, writes nothing; the single writers of the
command and clock topics); idempotence (a second run changes no file, no mode, no mtime and prints nothing); a
topology change re-signs exactly the documents that change; removed/added participants; renewal and a new CA;
test-only identities and topics ($GNC_PKI_EXTRA); the default directory ($GNC_PKI_DIR, then
$XDG_STATE_HOME/iss-gnc/pki, then ~/.local/state/iss-gnc/pki, as common/bus/security.cpp).

  python3 tests/integration/security/test_pki.py [--repo DIR]     exit 0 = all passed
"""
import argparse
import hashlib
import json
import os
import shutil
import stat
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

FAILURES = []


def check(cond, what):
    print(("ok     " if cond else "FAILED ") + what, flush=True)
    if not cond:
        FAILURES.append(what)
    return cond


def run(cmd, env=None, check_rc=True, **kw):
    p = subprocess.run(cmd, capture_output=True, text=True, env=env, **kw)
    if check_rc and p.returncode != 0:
        raise SystemExit(f"command failed ({p.returncode}): {' '.join(cmd)}\n{p.stdout}\n{p.stderr}")
    return p


def openssl(*args, check_rc=False):
    return run(["openssl", *args], check_rc=check_rc)


def snapshot(root):
    """path -> (kind, mode, mtime_ns, sha256) for everything under root (the lock file included)."""
    snap = {}
    for dirpath, dirnames, filenames in os.walk(root):
        st = os.stat(dirpath)
        snap[os.path.relpath(dirpath, root)] = ("d", stat.S_IMODE(st.st_mode), st.st_mtime_ns, "")
        for f in filenames:
            p = os.path.join(dirpath, f)
            st = os.stat(p)
            with open(p, "rb") as fh:
                digest = hashlib.sha256(fh.read()).hexdigest()
            snap[os.path.relpath(p, root)] = ("f", stat.S_IMODE(st.st_mode), st.st_mtime_ns, digest)
    return snap


def changed(a, b):
    return sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))


def expected_identities(topo):
    ids = {name: (set(p.get("reads", [])), set(p.get("writes", []))) for name, p in topo["participants"].items()}
    g = topo["participants"]["gnc-ground"]
    ids["ground-operator"] = (set(g.get("reads", [])), set(g.get("writes", [])))
    ids["viewer"] = (set(topo["topics"]), set())
    ids["replay"] = (set(), set(topo["topics"]))   # writes everything, but only on the replay domains (below)
    return ids


def smime_content(p7s, ca):
    p = openssl("smime", "-verify", "-text", "-CAfile", ca, "-in", p7s)
    return p.returncode, p.stdout.replace("\r\n", "\n")


def parse_permissions(text):
    root = ET.fromstring(text)
    grants = root.findall("./permissions/grant")
    assert len(grants) == 1, "one grant per permissions document"
    g = grants[0]
    rules = g.findall("allow_rule")
    pub, sub = set(), set()
    for r in rules:
        for t in r.findall("./publish/topics/topic"):
            pub.add(t.text)
        for t in r.findall("./subscribe/topics/topic"):
            sub.add(t.text)
    return {
        "subject": g.findtext("subject_name"),
        "default": g.findtext("default"),
        "deny_rules": len(g.findall("deny_rule")),
        "allow_rules": len(rules),
        "publish": pub,
        "subscribe": sub,
        "tags": [c.tag for c in g],
        "domains": [(int(r.findtext("min")), int(r.findtext("max"))) for r in g.findall("./allow_rule/domains/id_range")],
    }


def check_pki(pki, topo, label):
    ica, pca = f"{pki}/ca/identity_ca.pem", f"{pki}/ca/permissions_ca.pem"
    ids = expected_identities(topo)
    # modes
    for dirpath, _, filenames in os.walk(pki):
        check(stat.S_IMODE(os.stat(dirpath).st_mode) == 0o700, f"{label}: dir {os.path.relpath(dirpath, pki)} is 0700")
        for f in filenames:
            if f.endswith(".key") or f == "key.pem":
                p = os.path.join(dirpath, f)
                check(stat.S_IMODE(os.stat(p).st_mode) == 0o600, f"{label}: key {os.path.relpath(p, pki)} is 0600")
    # the identity set
    present = sorted(d for d in os.listdir(pki) if os.path.isdir(os.path.join(pki, d)) and d != "ca")
    check(present == sorted(ids), f"{label}: identities {present} == topology participants + ground-operator, viewer")
    # CAs
    check(openssl("x509", "-in", ica, "-noout", "-pubkey").stdout != openssl("x509", "-in", pca, "-noout", "-pubkey").stdout,
          f"{label}: identity CA and permissions CA are different keys")
    for ca in (ica, pca):
        txt = openssl("x509", "-in", ca, "-noout", "-text").stdout
        check("CA:TRUE" in txt and "prime256v1" in txt and "ecdsa-with-SHA256" in txt,
              f"{label}: {os.path.basename(ca)} is an EC P-256 ECDSA-SHA256 CA")
    # identities
    for name, (reads, writes) in sorted(ids.items()):
        cert, key = f"{pki}/{name}/cert.pem", f"{pki}/{name}/key.pem"
        check(openssl("verify", "-CAfile", ica, cert).returncode == 0, f"{label}: {name} cert verifies against the identity CA")
        check(openssl("verify", "-CAfile", pca, cert).returncode != 0, f"{label}: {name} cert does not verify against the permissions CA")
        subj = openssl("x509", "-in", cert, "-noout", "-subject", "-nameopt", "RFC2253").stdout.strip()
        check(subj == f"subject=CN={name},O=iss-gnc", f"{label}: {name} subject {subj}")
        txt = openssl("x509", "-in", cert, "-noout", "-text").stdout
        check("prime256v1" in txt and "Signature Algorithm: ecdsa-with-SHA256" in txt, f"{label}: {name} cert EC P-256 / ECDSA-SHA256")
        check(openssl("x509", "-in", cert, "-noout", "-pubkey").stdout == openssl("pkey", "-in", key, "-pubout").stdout,
              f"{label}: {name} key matches its cert")
        rc, content = smime_content(f"{pki}/{name}/permissions.p7s", pca)
        check(rc == 0, f"{label}: {name} permissions.p7s verifies against the permissions CA")
        check(smime_content(f"{pki}/{name}/permissions.p7s", ica)[0] != 0,
              f"{label}: {name} permissions.p7s does not verify against the identity CA")
        with open(f"{pki}/{name}/permissions.xml", encoding="utf-8") as f:
            xml = f.read()
        check(content == xml, f"{label}: {name} signed permissions = permissions.xml")
        perm = parse_permissions(content)
        check(perm["subject"] == f"CN={name},O=iss-gnc", f"{label}: {name} grant subject")
        check(perm["tags"] == ["subject_name", "validity", "allow_rule", "default"], f"{label}: {name} grant element order")
        check(perm["default"] == "DENY" and perm["deny_rules"] == 0 and perm["allow_rules"] == 1, f"{label}: {name} default DENY")
        check(perm["publish"] == writes, f"{label}: {name} publishes exactly {sorted(writes)}")
        check(perm["subscribe"] == reads, f"{label}: {name} subscribes exactly {sorted(reads)}")
        check(not any(c in t for t in perm["publish"] | perm["subscribe"] for c in "*?[]"), f"{label}: {name} no wildcards")
        replay = topo["replay"]["domains"]
        expected_domains = [(replay["min"], replay["max"])] if name == "replay" else [(0, 232)]
        check(perm["domains"] == expected_domains, f"{label}: {name} domains {perm['domains']}, expected {expected_domains}")
    # who may publish what
    # The replay identity writes every topic but cannot join a flight domain (the default 7, the tests' below 180).
    check(topo["replay"]["domains"]["min"] > 150, f"{label}: the replay domains {topo['replay']['domains']} overlap flight domains")
    pubs = {}
    for name in ids:
        if name == "replay":
            continue
        with open(f"{pki}/{name}/permissions.xml", encoding="utf-8") as f:
            for t in parse_permissions(f.read())["publish"]:
                pubs.setdefault(t, set()).add(name)
    check(pubs.get("ephemeris/state") == {"gnc-ephemeris"}, f"{label}: only gnc-ephemeris publishes ephemeris/state")
    check(pubs.get("attitude/command") == {"gnc-attitude-planner"}, f"{label}: only gnc-attitude-planner publishes attitude/command")
    check(pubs.get("ground/command") == {"gnc-ground", "ground-operator"}, f"{label}: only the ground identities publish ground/command")
    check(not any("viewer" in s for s in pubs.values()), f"{label}: viewer publishes nothing")
    # governance
    rc, gov_text = smime_content(f"{pki}/governance.p7s", pca)
    check(rc == 0, f"{label}: governance.p7s verifies against the permissions CA")
    with open(f"{pki}/governance.xml", encoding="utf-8") as f:
        check(gov_text == f.read(), f"{label}: signed governance = governance.xml")
    rule = ET.fromstring(gov_text).find("./domain_access_rules/domain_rule")
    check(rule.findtext("allow_unauthenticated_participants") == "false", f"{label}: governance: unauthenticated participants refused")
    check(rule.findtext("enable_join_access_control") == "true", f"{label}: governance: join access control")
    check(rule.findtext("discovery_protection_kind") in ("SIGN", "ENCRYPT"), f"{label}: governance: discovery protected")
    check(rule.findtext("liveliness_protection_kind") in ("SIGN", "ENCRYPT"), f"{label}: governance: liveliness protected")
    check(rule.findtext("rtps_protection_kind") in ("SIGN", "ENCRYPT"), f"{label}: governance: RTPS protected")
    topic_rules = {r.findtext("topic_expression"): r for r in rule.findall("./topic_access_rules/topic_rule")}
    check(sorted(topic_rules) == sorted(topo["topics"]), f"{label}: governance: one rule per topology topic, no catch-all")
    for t, r in sorted(topic_rules.items()):
        check(r.findtext("enable_read_access_control") == "true" and r.findtext("enable_write_access_control") == "true",
              f"{label}: governance: {t} read and write access control")
    for t in ("ground/command", "attitude/command"):
        if t in topic_rules:
            check(topic_rules[t].findtext("metadata_protection_kind") == "ENCRYPT"
                  and topic_rules[t].findtext("data_protection_kind") == "ENCRYPT", f"{label}: governance: {t} encrypted")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repo", default=os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "..")))
    args = ap.parse_args()
    script = os.path.join(args.repo, "deploy", "security", "make-pki.sh")
    with open(os.path.join(args.repo, "deploy", "graph", "topology.json"), encoding="utf-8") as f:
        topo = json.load(f)

    tmp = tempfile.mkdtemp(prefix="test-pki-")
    try:
        topo_path = os.path.join(tmp, "topology.json")
        with open(topo_path, "w", encoding="utf-8") as f:
            json.dump(topo, f, indent=1)
        env = dict(os.environ, GNC_TOPOLOGY=topo_path, GNC_PKI_VERBOSE="0")
        env.pop("GNC_PKI_DIR", None)
        env.pop("XDG_STATE_HOME", None)
        pki = os.path.join(tmp, "pki")

        def make(extra_env=None, args_=None):
            e = dict(env, **(extra_env or {}))
            return run(["bash", script] + ([pki] if args_ is None else args_), env=e)

        first = make()
        check("issued identity certificate" in first.stdout, "first run issues certificates")
        check_pki(pki, topo, "fresh")

        # idempotence
        before = snapshot(pki)
        second = make()
        check(second.stdout == "" and second.stderr == "", f"second run prints nothing (got {second.stdout!r}{second.stderr!r})")
        check(changed(before, snapshot(pki)) == [], "second run changes nothing (content, mode, mtime)")

        # topology change: a new topic written by the ephemeris and read by the actuator
        topo2 = json.loads(json.dumps(topo))
        topo2["topics"]["test/extra"] = {"type": "gnc::Extra", "rate": "test"}
        topo2["participants"]["gnc-ephemeris"]["writes"].append("test/extra")
        topo2["participants"]["gnc-actuator-sim"]["reads"].append("test/extra")
        with open(topo_path, "w", encoding="utf-8") as f:
            json.dump(topo2, f, indent=1)
        before = snapshot(pki)
        make()
        diff = changed(before, snapshot(pki))
        expect = {"governance.xml", "governance.p7s"}
        for n in ("gnc-ephemeris", "gnc-actuator-sim", "viewer", "replay"):  # viewer and replay cover every topic
            expect |= {f"{n}/permissions.xml", f"{n}/permissions.p7s", n}  # the directory's mtime: files replaced
        expect.add(".")
        check(set(diff) == expect, f"topology change: exactly the affected documents re-signed ({sorted(set(diff) ^ expect)} differ)")
        check_pki(pki, topo2, "topology+topic")

        # a participant removed, then back
        topo3 = json.loads(json.dumps(topo2))
        del topo3["participants"]["gnc-rendezvous-planner"]
        with open(topo_path, "w", encoding="utf-8") as f:
            json.dump(topo3, f, indent=1)
        make()
        check(not os.path.exists(f"{pki}/gnc-rendezvous-planner"), "a participant removed from the topology loses its identity")
        with open(topo_path, "w", encoding="utf-8") as f:
            json.dump(topo, f, indent=1)
        before = snapshot(pki)
        make()
        check(os.path.exists(f"{pki}/gnc-rendezvous-planner/cert.pem"), "a participant added gets an identity")
        keys_kept = all(before.get(f"{n}/key.pem") == snapshot(pki).get(f"{n}/key.pem")
                        for n in expected_identities(topo) if n != "gnc-rendezvous-planner")
        check(keys_kept, "the other identities' keys are kept")
        check_pki(pki, topo, "topology-restored")

        # a missing certificate is re-issued with the same key, nothing else changes
        before = snapshot(pki)
        os.remove(f"{pki}/gnc-ephemeris/cert.pem")
        make()
        diff = changed(before, snapshot(pki))
        check(set(diff) == {"gnc-ephemeris/cert.pem", "gnc-ephemeris"}, f"missing cert: only it is re-issued ({diff})")

        # renewal: certificates expiring within GNC_PKI_RENEW_DAYS are re-issued, keys kept, CAs kept
        before = snapshot(pki)
        make({"GNC_PKI_RENEW_DAYS": "400"})
        after = snapshot(pki)
        ids = expected_identities(topo)
        check(all(before[f"{n}/cert.pem"] != after[f"{n}/cert.pem"] for n in ids), "renewal: every identity cert re-issued")
        check(all(before[f"{n}/key.pem"] == after[f"{n}/key.pem"] for n in ids), "renewal: keys kept")
        check(before["ca/identity_ca.pem"] == after["ca/identity_ca.pem"], "renewal: the CA (3650 days) kept")
        check_pki(pki, topo, "renewed")

        # a new identity CA re-issues every identity certificate; permissions untouched
        os.remove(f"{pki}/ca/identity_ca.pem")
        os.remove(f"{pki}/ca/identity_ca.key")
        before = snapshot(pki)
        make()
        after = snapshot(pki)
        check(all(before[f"{n}/cert.pem"] != after[f"{n}/cert.pem"] for n in ids), "new identity CA: every cert re-issued")
        check(all(before[f"{n}/permissions.p7s"] == after[f"{n}/permissions.p7s"] for n in ids), "new identity CA: permissions kept")
        check_pki(pki, topo, "new-identity-ca")

        # a tampered signed document is re-signed
        with open(f"{pki}/viewer/permissions.p7s", "a", encoding="utf-8") as f:
            f.write("tampered\n")
        p = open(f"{pki}/viewer/permissions.p7s", encoding="utf-8").read().replace("ground/ack", "ground/acx")
        open(f"{pki}/viewer/permissions.p7s", "w", encoding="utf-8").write(p)
        make()
        check(smime_content(f"{pki}/viewer/permissions.p7s", f"{pki}/ca/permissions_ca.pem")[0] == 0,
              "a tampered permissions.p7s is re-signed")

        # test-only identities from $GNC_PKI_EXTRA (the fuzz tests' writer of input topics)
        extra_json = os.path.join(tmp, "extra.json")
        with open(extra_json, "w", encoding="utf-8") as f:
            json.dump({"topics": ["bench/ping"],
                       "identities": {"test-fuzzer": {"reads": ["ground/ack"], "writes": ["ephemeris/state", "attitude/command"]},
                                      "bench": {"reads": ["bench/ping"], "writes": ["bench/ping"]}}}, f)
        fuzz = os.path.join(tmp, "fuzz-pki")
        make({"GNC_PKI_EXTRA": extra_json}, args_=[fuzz])
        rc, content = smime_content(f"{fuzz}/test-fuzzer/permissions.p7s", f"{fuzz}/ca/permissions_ca.pem")
        perm = parse_permissions(content) if rc == 0 else {}
        check(rc == 0 and perm["publish"] == {"ephemeris/state", "attitude/command"} and perm["subscribe"] == {"ground/ack"},
              "GNC_PKI_EXTRA: a test identity with exactly its listed rights")
        with open(f"{fuzz}/governance.xml", encoding="utf-8") as f:
            check("<topic_expression>bench/ping</topic_expression>" in f.read(), "GNC_PKI_EXTRA: extra topics in that PKI's governance")
        with open(f"{pki}/governance.xml", encoding="utf-8") as f:
            check("bench/" not in f.read(), "the production governance has no extra topic")
        make(args_=[fuzz])
        check(not os.path.exists(f"{fuzz}/test-fuzzer"), "without GNC_PKI_EXTRA the test identity is removed again")

        # default directory: $GNC_PKI_DIR, else ~/.local/state/iss-gnc/pki
        alt = os.path.join(tmp, "alt")
        make({"GNC_PKI_DIR": alt}, args_=[])
        check(os.path.exists(f"{alt}/viewer/cert.pem"), "$GNC_PKI_DIR is the default directory")
        xdg = os.path.join(tmp, "xdg")
        make({"XDG_STATE_HOME": xdg}, args_=[])
        check(os.path.exists(f"{xdg}/iss-gnc/pki/viewer/cert.pem"), "else $XDG_STATE_HOME/iss-gnc/pki")
        home = os.path.join(tmp, "home")
        os.makedirs(home)
        env.pop("XDG_STATE_HOME", None)
        make({"HOME": home}, args_=[])
        check(os.path.exists(f"{home}/.local/state/iss-gnc/pki/viewer/cert.pem"), "else ~/.local/state/iss-gnc/pki")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    print(f"{len(FAILURES)} failure(s)")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
