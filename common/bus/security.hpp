#pragma once
// DDS-Security of a participant (docs/security.md): which identity it authenticates as, where the project PKI is
// (deploy/security/make-pki.sh makes it), and the transports it may use. Security is on unless `insecure`.
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace gnc::bus {

// A participant that cannot be secured as asked (no PKI, unknown identity): a configuration error, not a crash.
struct SecurityConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct BusSecurity {
  std::string identity;  // a certificate in the PKI: a service's name, ground-operator, viewer or replay
  std::string pki_dir;   // empty: $GNC_PKI_DIR, else $XDG_STATE_HOME/iss-gnc/pki, else ~/.local/state/iss-gnc/pki
  bool insecure = false; // no authentication, no access control, no encryption: for interop experiments only
  // Transports: shared memory plus UDPv4 on loopback only, unless this names the address of the interface to use
  // instead (a graph spread over hosts, docs/deployment.md; empty: $GNC_UDP_INTERFACE, else loopback).
  std::string udp_interface;
  // Messages the shared-memory port of this participant can queue before the sender drops (0: Fast DDS's 512). A
  // reader of every stream at once (the recorder) needs more than a service reading a few: docs/recording.md.
  std::uint32_t shm_port_queue_capacity = 0;
  // Short-lived tools (gnc-ground, gnc-replay, test peers) set this false and talk UDP only. Fast DDS 2.9.1 (Debian
  // 12) wedges a shared-memory port for good when it holds a message whose sender's segment is gone: a process that
  // exits while a service has not yet read its last messages (docs/architecture.md, Fault model).
  bool shared_memory = true;
  // Discovery through Fast DDS discovery servers ("IPv4:port", in server-id order: the primary first, then its
  // backups) instead of announcing to every peer, for a graph spread over hosts. Empty: $GNC_DISCOVERY_SERVERS
  // ("a:p;b:p"), else peer-to-peer discovery. Only on an insecure bus: Fast DDS 2.9.1 cannot authenticate through
  // a discovery server (docs/deployment.md), so a secured participant refuses servers rather than never match.
  std::vector<std::string> discovery_servers;
  // The other hosts' interface addresses (IPv4) that discovery announces to, unicast, with `udp_interface` (empty:
  // $GNC_PEERS, "a;b"). A graph over hosts without a discovery server: the secured one.
  std::vector<std::string> peers;
};

struct DiscoveryServerAddress {
  std::array<unsigned char, 4> ipv4{};
  std::uint16_t port = 0;
};

// "10.0.0.1" → the address; throws SecurityConfigError saying what is wrong with the text.
std::array<unsigned char, 4> parse_ipv4(const std::string& text, const std::string& what);

// "10.0.0.1:11811" → address and port; throws SecurityConfigError saying what is wrong with the text.
DiscoveryServerAddress parse_discovery_server(const std::string& text);

// The servers a participant uses: `configured` if it names any, else those of $GNC_DISCOVERY_SERVERS.
std::vector<std::string> effective_discovery_servers(const std::vector<std::string>& configured);

// The list `configured`, else the ';'-separated list in the environment variable `env` (empty items skipped).
std::vector<std::string> configured_or_env(const std::vector<std::string>& configured, const char* env);

std::string default_pki_dir();

// Adds the security plugins' properties (PKI-DH authentication, Access-Permissions with the PKI's signed
// governance and the identity's signed permissions, AES-GCM-GMAC crypto) and the transport policy to `qos`.
// Throws SecurityConfigError naming the missing file or identity.
void apply_security(const BusSecurity& security, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace gnc::bus
