#!/usr/bin/env python3
"""DDS-Security governance and permissions documents from deploy/graph/topology.json (python3 stdlib only).

The topology is the one source of truth: every participant listed there gets an identity whose permissions allow it
to publish exactly its "writes" and subscribe exactly its "reads"; two more identities are derived from it:
  ground-operator  the operator: the rights of "gnc-ground" (the single topology entry for the ground tools)
  viewer           read-only: subscribes every topic of "topics", publishes nothing
  replay           gnc-replay: publishes every topic, subscribes none, and only on the topology's replay domains
                   ("replay": {"domains": {"min", "max"}}): a replay can never join a flight domain
Everything else is denied (<default>DENY</default>; topics absent from the governance cannot be used at all).

Test-only additions come from --extra FILE (for a test PKI in its own directory, never the production one):
  {"topics": ["bench/ping", ...],                                   optional: topics added to the governance
   "identities": {"name": {"reads": [...], "writes": [...]}, ...}}  identities over topology + extra topics
e.g. a fuzzer allowed to write the services' input topics, or the bus-latency benchmark's bench/ping, bench/pong.

Usage:
  make_permissions.py --topology T [--extra F] --list-identities          one "name<TAB>subject" line per identity
  make_permissions.py --topology T [--extra F] --out-dir D [--not-before ISO] [--not-after ISO]
      writes D/governance.xml and D/<identity>/permissions.xml (unsigned; make-pki.sh signs them). A file whose
      content would not change is not rewritten (its mtime stays), so make-pki.sh re-signs only what changed.
      Prints one line per file: "unchanged PATH" or "written PATH".

Formats follow the OMG DDS-Security 1.1 XSDs in the element order Fast DDS 2.9's parsers require (they check the
order strictly). Subject names are RFC 2253 strings as Fast DDS prints the certificate subject: the certificate is
made with -subj "/O=iss-gnc/CN=<name>", printed "CN=<name>,O=iss-gnc".
"""
import argparse
import json
import os
import re
import sys
import tempfile
from xml.sax.saxutils import escape

ORGANIZATION = "iss-gnc"
GROUND_ENTRY = "gnc-ground"
# Fast DDS accepts domain ids 0..232; the project's Bus refuses ids above 200.
DOMAIN_MIN, DOMAIN_MAX = 0, 232
# Topics whose discovery metadata and payload are encrypted (commands); every other topic is authenticated by the
# participant-wide RTPS signature (rtps_protection_kind SIGN) and its discovery/liveliness are encrypted.
ENCRYPTED_TOPICS = ("ground/command", "attitude/command")
DEFAULT_NOT_BEFORE = "2020-01-01T00:00:00"
DEFAULT_NOT_AFTER = "2099-12-31T23:59:59"


def subject_of(name):
    return f"CN={name},O={ORGANIZATION}"


def load_topology(path):
    with open(path, encoding="utf-8") as f:
        topo = json.load(f)
    topics = list(topo["topics"].keys())
    participants = topo["participants"]
    if GROUND_ENTRY not in participants:
        raise SystemExit(f"{path}: no '{GROUND_ENTRY}' participant (the ground tools' entry)")
    for name, p in participants.items():
        # the name is a directory of the PKI and a DN component: keep it plain
        if not re.fullmatch(r"[a-z0-9][a-z0-9-]*", name) or name in ("ca", "ground-operator", "viewer", "replay"):
            raise SystemExit(f"{path}: participant name {name!r} not usable as an identity")
        for direction in ("reads", "writes"):
            for t in p.get(direction, []):
                if t not in topo["topics"]:
                    raise SystemExit(f"{path}: {name} {direction} unknown topic {t!r}")
    replay = None
    if "replay" in topo:
        d = topo["replay"].get("domains", {})
        lo, hi = d.get("min"), d.get("max")
        if type(lo) is not int or type(hi) is not int or not DOMAIN_MIN <= lo <= hi <= DOMAIN_MAX:
            raise SystemExit(f"{path}: replay.domains needs integers min <= max within [{DOMAIN_MIN}, {DOMAIN_MAX}]")
        replay = (lo, hi)
    return topics, participants, replay


def load_extra(path, topics, taken):
    """(extra topic names, {name: {"reads": [...], "writes": [...]}})"""
    with open(path, encoding="utf-8") as f:
        extra = json.load(f)
    unknown = set(extra) - {"topics", "identities"}
    if unknown:
        raise SystemExit(f"{path}: unknown keys {sorted(unknown)} (expected 'topics', 'identities')")
    extra_topics = [t for t in extra.get("topics", []) if t not in topics]
    known = set(topics) | set(extra_topics)
    ids = extra.get("identities", {})
    for name, p in ids.items():
        if not re.fullmatch(r"[a-z0-9][a-z0-9-]*", name) or name == "ca" or name in taken:
            raise SystemExit(f"{path}: extra identity name {name!r} not usable")
        for t in p.get("reads", []) + p.get("writes", []):
            if t not in known:
                raise SystemExit(f"{path}: {name} uses unknown topic {t!r}")
    return extra_topics, ids


def identities(topics, participants, extra=None, replay=None):
    """name -> (reads, writes, (domain min, domain max)), in a stable order: topology participants, ground-operator,
    viewer, replay (when the topology has replay domains), extras."""
    every = (DOMAIN_MIN, DOMAIN_MAX)
    result = {}
    for name, p in participants.items():
        result[name] = (list(p.get("reads", [])), list(p.get("writes", [])), every)
    ground = participants[GROUND_ENTRY]
    result["ground-operator"] = (list(ground.get("reads", [])), list(ground.get("writes", [])), every)
    result["viewer"] = (list(topics), [], every)
    if replay:
        result["replay"] = ([], list(topics), replay)
    for name, p in (extra or {}).items():
        result[name] = (list(p.get("reads", [])), list(p.get("writes", [])), every)
    return result


def domains_xml(indent, lo=DOMAIN_MIN, hi=DOMAIN_MAX):
    return (f"{indent}<domains>\n"
            f"{indent}  <id_range><min>{lo}</min><max>{hi}</max></id_range>\n"
            f"{indent}</domains>\n")


def governance_xml(topics):
    # Topic rules are matched first-match by fnmatch (no FNM_PATHNAME: '*' would also match '/'); every topic is
    # named literally and there is no catch-all, so a topic outside the topology has no rule and Fast DDS refuses
    # to create any endpoint on it.
    rules = []
    ordered = [t for t in ENCRYPTED_TOPICS if t in topics] + [t for t in topics if t not in ENCRYPTED_TOPICS]
    for t in ordered:
        protect = "ENCRYPT" if t in ENCRYPTED_TOPICS else "NONE"
        rules.append(
            "        <topic_rule>\n"
            f"          <topic_expression>{escape(t)}</topic_expression>\n"
            "          <enable_discovery_protection>true</enable_discovery_protection>\n"
            "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
            "          <enable_read_access_control>true</enable_read_access_control>\n"
            "          <enable_write_access_control>true</enable_write_access_control>\n"
            f"          <metadata_protection_kind>{protect}</metadata_protection_kind>\n"
            f"          <data_protection_kind>{protect}</data_protection_kind>\n"
            "        </topic_rule>\n")
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            "<!-- Generated by deploy/security/make_permissions.py from deploy/graph/topology.json: do not edit. -->\n"
            '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"\n'
            '     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_governance.xsd">\n'
            "  <domain_access_rules>\n"
            "    <domain_rule>\n"
            + domains_xml("      ") +
            "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
            "      <enable_join_access_control>true</enable_join_access_control>\n"
            "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
            "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
            "      <rtps_protection_kind>SIGN</rtps_protection_kind>\n"
            "      <topic_access_rules>\n"
            + "".join(rules) +
            "      </topic_access_rules>\n"
            "    </domain_rule>\n"
            "  </domain_access_rules>\n"
            "</dds>\n")


def topics_xml(tag, names, indent):
    if not names:  # Fast DDS rejects an empty <topics>: the whole <publish>/<subscribe> is left out instead
        return ""
    inner = "".join(f"{indent}    <topic>{escape(t)}</topic>\n" for t in names)
    return f"{indent}<{tag}>\n{indent}  <topics>\n{inner}{indent}  </topics>\n{indent}</{tag}>\n"


def permissions_xml(name, reads, writes, domains, not_before, not_after):
    ind = "        "
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            "<!-- Generated by deploy/security/make_permissions.py from deploy/graph/topology.json: do not edit. -->\n"
            '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"\n'
            '     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">\n'
            "  <permissions>\n"
            f'    <grant name="{escape(name)}">\n'
            f"      <subject_name>{escape(subject_of(name))}</subject_name>\n"
            "      <validity>\n"
            f"        <not_before>{not_before}</not_before>\n"
            f"        <not_after>{not_after}</not_after>\n"
            "      </validity>\n"
            "      <allow_rule>\n"
            + domains_xml(ind, *domains)
            + topics_xml("publish", sorted(writes), ind)
            + topics_xml("subscribe", sorted(reads), ind) +
            "      </allow_rule>\n"
            "      <default>DENY</default>\n"
            "    </grant>\n"
            "  </permissions>\n"
            "</dds>\n")


def write_if_changed(path, text):
    try:
        with open(path, encoding="utf-8") as f:
            if f.read() == text:
                print(f"unchanged {path}")
                return
    except FileNotFoundError:
        pass
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path), prefix=".tmp-")
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(text)
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)
    print(f"written {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--topology", required=True)
    ap.add_argument("--out-dir")
    ap.add_argument("--list-identities", action="store_true")
    ap.add_argument("--extra", help="JSON file of test-only identities")
    ap.add_argument("--not-before", default=DEFAULT_NOT_BEFORE, help="permissions validity start, YYYY-MM-DDTHH:MM:SS")
    ap.add_argument("--not-after", default=DEFAULT_NOT_AFTER, help="permissions validity end, YYYY-MM-DDTHH:MM:SS")
    args = ap.parse_args()
    topics, participants, replay = load_topology(args.topology)
    extra_topics, extra = [], None
    if args.extra:
        extra_topics, extra = load_extra(args.extra, topics, set(participants) | {"ground-operator", "viewer", "replay"})
    ids = identities(topics, participants, extra, replay)
    if args.list_identities:
        for name in ids:
            print(f"{name}\t{subject_of(name)}")
        return 0
    if not args.out_dir:
        ap.error("--out-dir or --list-identities is required")
    write_if_changed(os.path.join(args.out_dir, "governance.xml"), governance_xml(topics + extra_topics))
    for name, (reads, writes, domains) in ids.items():
        write_if_changed(os.path.join(args.out_dir, name, "permissions.xml"),
                         permissions_xml(name, reads, writes, domains, args.not_before, args.not_after))
    return 0


if __name__ == "__main__":
    sys.exit(main())
