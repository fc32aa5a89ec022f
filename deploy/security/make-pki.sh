#!/usr/bin/env bash
# The project's DDS-Security PKI, made with Debian's openssl only. Idempotent: a re-run keeps every key,
# certificate and signed document that is still good and changes nothing else (no file is rewritten).
#
#   deploy/security/make-pki.sh [DIR]      DIR: first argument, else $GNC_PKI_DIR, else $XDG_STATE_HOME/iss-gnc/pki,
#                                          else ~/.local/state/iss-gnc/pki (common/bus/security.cpp looks there too)
#
# Environment: GNC_TOPOLOGY (default ../graph/topology.json: deploy/graph/ or <prefix>/share/iss-gnc/graph/), GNC_PKI_EXTRA (a JSON file of test-only identities
# and topics, see make_permissions.py; for test PKIs in their own directory only), GNC_PKI_CA_DAYS (3650), GNC_PKI_CERT_DAYS (365),
# GNC_PKI_RENEW_DAYS (30: a certificate expiring within this many days is renewed), GNC_PKI_VERBOSE=1 (also say
# what was kept). Prints one line per change, nothing when nothing changed; exit 0 on success, 1 on failure.
#
# Layout (DIR and every directory below it 0700, private keys 0600; DIR is outside the git tree: never commit it):
#   ca/identity_ca.pem  ca/identity_ca.key         identity CA (signs the participants' identity certificates)
#   ca/permissions_ca.pem  ca/permissions_ca.key   permissions CA (signs governance and permissions documents)
#   governance.xml  governance.p7s                 governance (generated from the topology) and its S/MIME signature
#   <identity>/cert.pem  <identity>/key.pem        identity certificate (subject CN=<identity>,O=iss-gnc) and key
#   <identity>/permissions.xml  permissions.p7s    its permissions (from the topology) and their S/MIME signature
# Identities: every participant of the topology, ground-operator (gnc-ground's rights) and viewer (reads all).
# Keys are EC prime256v1, certificates ECDSA-SHA256 (what Fast DDS 2.9's builtin.PKI-DH accepts).
#
# A key is regenerated only when missing or unreadable (or not P-256); a certificate when missing, expiring, not
# matching its key, with the wrong subject, or not verifying against its CA (so a new CA re-issues everything it
# signs); a signed document when its signature is missing, does not verify against the permissions CA, or does not
# contain exactly the document generated from the current topology. Identities no longer in the topology are
# removed.
set -euo pipefail
umask 077

# deploy/security/ in the source tree, <prefix>/share/iss-gnc/security/ installed (bin/gnc-make-pki links here):
# either way the topology is in ../graph/.
here="$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")"
home="${HOME:-$(getent passwd "$(id -u)" | cut -d: -f6)}"
state="${XDG_STATE_HOME:-$home/.local/state}"
dir="${1:-${GNC_PKI_DIR:-$state/iss-gnc/pki}}"
topology="${GNC_TOPOLOGY:-$here/../graph/topology.json}"
ca_days="${GNC_PKI_CA_DAYS:-3650}"
cert_days="${GNC_PKI_CERT_DAYS:-365}"
renew_days="${GNC_PKI_RENEW_DAYS:-30}"
verbose="${GNC_PKI_VERBOSE:-0}"
org="iss-gnc"

say() { echo "make-pki: $*"; }
note() { [ "$verbose" = 1 ] && echo "make-pki: $*" || true; }
die() { echo "make-pki: ERROR: $*" >&2; exit 1; }

command -v openssl >/dev/null || die "openssl not found (apt-get install openssl)"
command -v python3 >/dev/null || die "python3 not found"
[ -r "$topology" ] || die "$topology: cannot read the topology"
gen_args=(--topology "$topology")
if [ -n "${GNC_PKI_EXTRA:-}" ]; then
  [ -r "$GNC_PKI_EXTRA" ] || die "$GNC_PKI_EXTRA: cannot read the extra identities"
  gen_args+=(--extra "$GNC_PKI_EXTRA")
fi

mkdir -p "$dir" "$dir/ca"
chmod 0700 "$dir" "$dir/ca"
dir="$(cd "$dir" && pwd)"
# One run at a time (parallel test runs may share a directory).
exec 9>>"$dir/.lock"
flock 9

# Scratch outside DIR, so that a run that changes nothing leaves DIR's mtime alone too.
work="$(mktemp -d "${TMPDIR:-/tmp}/make-pki.XXXXXX")"
trap 'rm -rf "$work"' EXIT

# put SRC DEST MODE: atomic replace (a temporary name in DEST's directory, then rename).
put() {
  cp -f "$1" "$2.new"
  chmod "$3" "$2.new"
  mv -f "$2.new" "$2"
}

renew_s=$((renew_days * 86400))

# key_ok KEY: readable EC P-256 private key.
key_ok() {
  [ -s "$1" ] && openssl pkey -in "$1" -noout -text 2>/dev/null | grep -q 'prime256v1'
}

# ensure_key KEY LABEL
ensure_key() {
  if key_ok "$1"; then
    note "kept key $1"
  else
    openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out "$work/key.pem" 2>/dev/null \
      || die "cannot generate key $1"
    put "$work/key.pem" "$1" 0600
    say "generated $2 key $1"
  fi
  chmod 0600 "$1"
}

# cert_ok CERT KEY SUBJECT [CA]: exists, not expiring, matches KEY, has SUBJECT (RFC 2253), ECDSA-SHA256, verifies.
cert_ok() {
  local cert="$1" key="$2" subject="$3" ca="${4:-}"
  [ -s "$cert" ] || return 1
  openssl x509 -in "$cert" -noout -checkend "$renew_s" >/dev/null 2>&1 || return 1
  [ "$(openssl x509 -in "$cert" -noout -pubkey 2>/dev/null)" = "$(openssl pkey -in "$key" -pubout 2>/dev/null)" ] || return 1
  [ "$(openssl x509 -in "$cert" -noout -subject -nameopt RFC2253 2>/dev/null)" = "subject=$subject" ] || return 1
  openssl x509 -in "$cert" -noout -text 2>/dev/null | grep -q 'Signature Algorithm: ecdsa-with-SHA256' || return 1
  if [ -n "$ca" ]; then
    openssl verify -CAfile "$ca" "$cert" >/dev/null 2>&1 || return 1
  fi
}

# ensure_ca NAME "Common Name": self-signed CA. keyUsage includes digitalSignature because the permissions CA signs
# the S/MIME documents itself (OpenSSL's S/MIME signer check requires it).
ensure_ca() {
  local name="$1" cn="$2" key="$dir/ca/$1.key" cert="$dir/ca/$1.pem"
  ensure_key "$key" "$name"
  if cert_ok "$cert" "$key" "CN=$cn,O=$org"; then
    note "kept $cert"
    return
  fi
  openssl req -new -x509 -sha256 -key "$key" -days "$ca_days" -subj "/O=$org/CN=$cn" \
    -set_serial "0x$(openssl rand -hex 16)" \
    -addext "basicConstraints=critical,CA:TRUE" \
    -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" \
    -addext "subjectKeyIdentifier=hash" \
    -out "$work/ca.pem" 2>"$work/err" || die "cannot make $cert: $(cat "$work/err")"
  put "$work/ca.pem" "$cert" 0644
  say "issued CA certificate $cert (CN=$cn,O=$org, $ca_days days)"
}

# ensure_identity NAME
ensure_identity() {
  local name="$1" idir="$dir/$1"
  local key="$idir/key.pem" cert="$idir/cert.pem" ca="$dir/ca/identity_ca.pem"
  mkdir -p "$idir"
  chmod 0700 "$idir"
  ensure_key "$key" "$name"
  if cert_ok "$cert" "$key" "CN=$name,O=$org" "$ca"; then
    note "kept $cert"
    return
  fi
  cat >"$work/leaf.ext" <<'EOF'
basicConstraints=critical,CA:FALSE
keyUsage=critical,digitalSignature,keyAgreement
subjectKeyIdentifier=hash
authorityKeyIdentifier=keyid
EOF
  openssl req -new -sha256 -key "$key" -subj "/O=$org/CN=$name" -out "$work/leaf.csr" 2>"$work/err" \
    || die "cannot make the request for $name: $(cat "$work/err")"
  openssl x509 -req -sha256 -in "$work/leaf.csr" -CA "$ca" -CAkey "$dir/ca/identity_ca.key" \
    -set_serial "0x$(openssl rand -hex 16)" -days "$cert_days" -extfile "$work/leaf.ext" \
    -out "$work/leaf.pem" 2>"$work/err" || die "cannot issue the certificate of $name: $(cat "$work/err")"
  put "$work/leaf.pem" "$cert" 0644
  say "issued identity certificate $cert (CN=$name,O=$org, $cert_days days)"
}

# ensure_signed XML P7S: P7S = XML signed (S/MIME, clear text) by the permissions CA, exactly. (-text signs the
# canonical CRLF form; verification gives CRLF back, hence the tr.)
ensure_signed() {
  local xml="$1" p7s="$2" pca="$dir/ca/permissions_ca.pem"
  if [ -s "$p7s" ] &&
     openssl smime -verify -text -CAfile "$pca" -in "$p7s" -out "$work/content" >/dev/null 2>&1 &&
     tr -d '\r' <"$work/content" | cmp -s - "$xml"; then
    note "kept $p7s"
    return
  fi
  openssl smime -sign -text -in "$xml" -signer "$pca" -inkey "$dir/ca/permissions_ca.key" -md sha256 \
    -out "$work/signed.p7s" 2>"$work/err" || die "cannot sign $xml: $(cat "$work/err")"
  put "$work/signed.p7s" "$p7s" 0644
  say "signed $p7s"
}

ensure_ca identity_ca "iss-gnc identity CA"
ensure_ca permissions_ca "iss-gnc permissions CA"

python3 "$here/make_permissions.py" "${gen_args[@]}" --list-identities >"$work/ids" || die "make_permissions.py failed"
mapfile -t names < <(cut -f1 "$work/ids")
[ "${#names[@]}" -gt 0 ] || die "no identities from $topology"

# Identities no longer in the topology: their directories go (only directories this script made).
for d in "$dir"/*/; do
  n="$(basename "$d")"
  [ "$n" = ca ] && continue
  keep=0
  for m in "${names[@]}"; do [ "$m" = "$n" ] && keep=1; done
  if [ "$keep" = 0 ] && [ -e "$d/cert.pem" -o -e "$d/key.pem" -o -e "$d/permissions.xml" ]; then
    rm -rf -- "$d"
    say "removed identity $n (not in $topology)"
  fi
done

for n in "${names[@]}"; do ensure_identity "$n"; done

python3 "$here/make_permissions.py" "${gen_args[@]}" --out-dir "$dir" >"$work/gen" \
  || die "make_permissions.py failed"
while read -r state path; do
  [ "$state" = written ] && say "generated $path"
done <"$work/gen"

ensure_signed "$dir/governance.xml" "$dir/governance.p7s"
for n in "${names[@]}"; do ensure_signed "$dir/$n/permissions.xml" "$dir/$n/permissions.p7s"; done

note "PKI in $dir: ${#names[@]} identities (${names[*]})"
