#include "bus/security.hpp"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

namespace gnc::bus {

namespace fs = std::filesystem;

std::string default_pki_dir() {
  if (const char* env = std::getenv("GNC_PKI_DIR"); env && *env) return env;
  if (const char* state = std::getenv("XDG_STATE_HOME"); state && *state) return std::string(state) + "/iss-gnc/pki";
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : "/root") + "/.local/state/iss-gnc/pki";
}

namespace {

std::string readable_file_uri(const fs::path& path, const std::string& what) {
  if (!std::ifstream(path))
    throw SecurityConfigError(what + " " + path.string() + " is missing or unreadable (make the PKI with "
                              "deploy/security/make-pki.sh, or pass --insecure for an unauthenticated bus)");
  return "file://" + fs::absolute(path).string();  // Fast DDS 2.9 accepts only the file:// form
}

// Participant ids the bus uses (1 + pid % 100, common/bus/bus.cpp) plus Fast DDS's own picks when one is taken:
// initial peers are sent to the metatraffic port of every id in [0, kParticipantIdRange).
constexpr std::uint32_t kParticipantIdRange = 120;

void limit_transports(const BusSecurity& security, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  using namespace eprosima::fastdds::rtps;
  using eprosima::fastrtps::rtps::Locator_t;
  // Shared memory between the long-lived processes of this host, and UDP only on loopback (or on the one interface asked
  // for): the bus is not reachable from the LAN by default.
  qos.transport().use_builtin_transports = false;
  if (security.shared_memory) {
    auto shm = std::make_shared<SharedMemTransportDescriptor>();
    if (security.shm_port_queue_capacity > 0) shm->port_queue_capacity(security.shm_port_queue_capacity);
    qos.transport().user_transports.push_back(shm);
  }
  auto udp = std::make_shared<UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back(security.udp_interface.empty() ? "127.0.0.1" : security.udp_interface);
  if (security.udp_interface.empty()) {
    // Discovery (and with it every authentication handshake) through ONE socket, hence one receive thread: by
    // default announcements arrive on the multicast, UDP-unicast and shared-memory metatraffic ports at once,
    // and Fast DDS 2.9.1 matches a new peer's handshake endpoints through shared, unlocked scratch proxies
    // (SecurityManager::match_builtin_endpoints; fixed upstream in 2.9.2, not in Debian's 2.9.1), so two peers
    // discovered at the same instant could leave one pair that never authenticates. Unicast to the loopback
    // ports of every participant id replaces multicast. Samples still go over shared memory.
    udp->maxInitialPeersRange = kParticipantIdRange;
    auto& builtin = qos.wire_protocol().builtin;
    builtin.metatrafficMulticastLocatorList.clear();
    builtin.metatrafficUnicastLocatorList.clear();
    builtin.initialPeersList.clear();
    Locator_t loopback;
    loopback.kind = LOCATOR_KIND_UDPv4;
    eprosima::fastrtps::rtps::IPLocator::setIPv4(loopback, 127, 0, 0, 1);
    loopback.port = 0;  // Fast DDS fills in the metatraffic port of this participant's id
    builtin.metatrafficUnicastLocatorList.push_back(loopback);
    builtin.initialPeersList.push_back(loopback);  // port 0: every id in maxInitialPeersRange
  }
  qos.transport().user_transports.push_back(udp);
}

}  // namespace

void apply_security(const BusSecurity& security, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  limit_transports(security, qos);
  if (security.insecure) return;
  if (security.identity.empty()) throw SecurityConfigError("no DDS-Security identity given for this participant");
  const fs::path pki = security.pki_dir.empty() ? fs::path(default_pki_dir()) : fs::path(security.pki_dir);
  const fs::path id_dir = pki / security.identity;
  if (!fs::is_directory(id_dir))
    throw SecurityConfigError("identity '" + security.identity + "' not in the PKI " + pki.string() +
                              " (make it with deploy/security/make-pki.sh; identities are the topology's participants, "
                              "ground-operator, viewer and replay)");
  auto& props = qos.properties().properties();
  const auto set = [&props](const std::string& name, const std::string& value) { props.emplace_back(name, value); };
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", readable_file_uri(pki / "ca" / "identity_ca.pem", "identity CA"));
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", readable_file_uri(id_dir / "cert.pem", "identity certificate"));
  set("dds.sec.auth.builtin.PKI-DH.private_key", readable_file_uri(id_dir / "key.pem", "private key"));
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca",
      readable_file_uri(pki / "ca" / "permissions_ca.pem", "permissions CA"));
  set("dds.sec.access.builtin.Access-Permissions.governance", readable_file_uri(pki / "governance.p7s", "signed governance"));
  set("dds.sec.access.builtin.Access-Permissions.permissions",
      readable_file_uri(id_dir / "permissions.p7s", "signed permissions"));
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace gnc::bus
