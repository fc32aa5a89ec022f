#pragma once
// DDS-Security of a participant (docs/security.md): which identity it authenticates as, where the project PKI is
// (deploy/security/make-pki.sh makes it), and the transports it may use. Security is on unless `insecure`.
#include <cstdint>
#include <stdexcept>
#include <string>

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
  // Transports: shared memory plus UDPv4 on loopback only, unless this names an interface address to open
  // (multi-host use; docs/security.md).
  std::string udp_interface;
  // Messages the shared-memory port of this participant can queue before the sender drops (0: Fast DDS's 512). A
  // reader of every stream at once (the recorder) needs more than a service reading a few: docs/recording.md.
  std::uint32_t shm_port_queue_capacity = 0;
  // Short-lived tools (gnc-ground, gnc-replay, test peers) set this false and talk UDP only. Fast DDS 2.9.1 (Debian
  // 12) wedges a shared-memory port for good when it holds a message whose sender's segment is gone: a process that
  // exits while a service has not yet read its last messages (docs/architecture.md, Fault model).
  bool shared_memory = true;
};

std::string default_pki_dir();

// Adds the security plugins' properties (PKI-DH authentication, Access-Permissions with the PKI's signed
// governance and the identity's signed permissions, AES-GCM-GMAC crypto) and the transport policy to `qos`.
// Throws SecurityConfigError naming the missing file or identity.
void apply_security(const BusSecurity& security, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace gnc::bus
