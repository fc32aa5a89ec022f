#include "bus/security.hpp"

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <fastdds/rtps/attributes/ServerAttributes.h>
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

std::array<unsigned char, 4> parse_ipv4(const std::string& text, const std::string& what) {
  std::array<unsigned char, 4> ipv4{};
  std::istringstream in(text);
  for (std::size_t i = 0; i < 4; ++i) {
    int octet = -1;
    char dot = '.';
    if ((i > 0 && !(in >> dot)) || dot != '.' || !std::isdigit(in.peek()) || !(in >> octet) || octet > 255)
      throw SecurityConfigError(what + " '" + text + "': not an IPv4 address");
    ipv4[i] = static_cast<unsigned char>(octet);
  }
  if (in.peek() != std::char_traits<char>::eof()) throw SecurityConfigError(what + " '" + text + "': not an IPv4 address");
  return ipv4;
}

DiscoveryServerAddress parse_discovery_server(const std::string& text) {
  const auto colon = text.rfind(':');
  const std::string expected = " (expected IPv4:port, e.g. 10.0.0.1:11811)";
  if (colon == std::string::npos) throw SecurityConfigError("discovery server '" + text + "': no port" + expected);
  DiscoveryServerAddress a;
  try {
    a.ipv4 = parse_ipv4(text.substr(0, colon), "discovery server");
  } catch (const SecurityConfigError& e) {
    throw SecurityConfigError(e.what() + expected);
  }
  const std::string port = text.substr(colon + 1);
  const auto bad_port = [&](const std::string& why) {
    return SecurityConfigError("discovery server '" + text + "': " + why + expected);
  };
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos)
    throw bad_port("port is not a number");
  const int value = std::stoi(port);
  if (value < 1 || value > 65535) throw bad_port("port out of range [1, 65535]");
  a.port = static_cast<std::uint16_t>(value);
  return a;
}

std::vector<std::string> configured_or_env(const std::vector<std::string>& configured, const char* env) {
  if (!configured.empty()) return configured;
  std::vector<std::string> items;
  const char* value = std::getenv(env);
  std::istringstream list(value ? value : "");
  for (std::string item; std::getline(list, item, ';');)
    if (!item.empty()) items.push_back(item);
  return items;
}

std::vector<std::string> effective_discovery_servers(const std::vector<std::string>& configured) {
  return configured_or_env(configured, "GNC_DISCOVERY_SERVERS");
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

eprosima::fastrtps::rtps::Locator_t udp_locator(const std::array<unsigned char, 4>& ipv4) {
  eprosima::fastrtps::rtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(locator, ipv4[0], ipv4[1], ipv4[2], ipv4[3]);
  locator.port = 0;  // Fast DDS fills in the metatraffic port of the participant id (initial peers: every id in range)
  return locator;
}

// A discovery-server client: participants announce themselves to the servers only, which relay what each one
// needs; a client of every server, so that discovery survives the loss of any one (each server knows every client).
void use_discovery_servers(const std::vector<std::string>& servers, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  using namespace eprosima::fastrtps::rtps;
  auto& builtin = qos.wire_protocol().builtin;
  builtin.discovery_config.discoveryProtocol = DiscoveryProtocol_t::CLIENT;
  builtin.metatrafficMulticastLocatorList.clear();
  builtin.initialPeersList.clear();
  builtin.discovery_config.m_DiscoveryServers.clear();
  for (std::size_t id = 0; id < servers.size(); ++id) {
    const DiscoveryServerAddress a = parse_discovery_server(servers[id]);
    RemoteServerAttributes server;
    // `fastdds discovery -i N` serves under the default prefix of id N: the position in the list is that id.
    eprosima::fastdds::rtps::get_server_client_default_guidPrefix(static_cast<int>(id), server.guidPrefix);
    Locator_t locator = udp_locator(a.ipv4);
    locator.port = a.port;
    server.metatrafficUnicastLocatorList.push_back(locator);
    builtin.discovery_config.m_DiscoveryServers.push_back(server);
  }
}

void limit_transports(const BusSecurity& security, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  using namespace eprosima::fastdds::rtps;
  // Shared memory between the long-lived processes of this host, and UDP on one interface only: loopback unless
  // another is asked for, so the bus is not reachable from the LAN by default.
  qos.transport().use_builtin_transports = false;
  if (security.shared_memory) {
    auto shm = std::make_shared<SharedMemTransportDescriptor>();
    if (security.shm_port_queue_capacity > 0) shm->port_queue_capacity(security.shm_port_queue_capacity);
    qos.transport().user_transports.push_back(shm);
  }
  std::vector<std::string> named;
  if (!security.udp_interface.empty()) named.push_back(security.udp_interface);
  named = configured_or_env(named, "GNC_UDP_INTERFACE");
  const std::string interface = named.empty() ? "127.0.0.1" : named.front();
  const auto own = parse_ipv4(interface, "UDP interface");
  auto udp = std::make_shared<UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back(interface);
  const std::vector<std::string> servers = effective_discovery_servers(security.discovery_servers);
  const std::vector<std::string> peers = configured_or_env(security.peers, "GNC_PEERS");
  if (!servers.empty()) {
    use_discovery_servers(servers, qos);
  } else {
    if (interface != "127.0.0.1" && peers.empty())
      throw SecurityConfigError("UDP interface " + interface + " given without a peer to discover: name the other "
                                "hosts' addresses (--peer ADDR, or $GNC_PEERS) or a discovery server");
    // Discovery (and with it every authentication handshake) through ONE socket, hence one receive thread: by
    // default announcements arrive on the multicast, UDP-unicast and shared-memory metatraffic ports at once,
    // and Fast DDS 2.9.1 matches a new peer's handshake endpoints through shared, unlocked scratch proxies
    // (SecurityManager::match_builtin_endpoints; fixed upstream in 2.9.2, not in Debian's 2.9.1), so two peers
    // discovered at the same instant could leave one pair that never authenticates. Unicast to the ports of every
    // participant id on this interface and on each peer host replaces multicast. Samples between processes of one
    // host still go over shared memory.
    udp->maxInitialPeersRange = kParticipantIdRange;
    auto& builtin = qos.wire_protocol().builtin;
    builtin.metatrafficMulticastLocatorList.clear();
    builtin.metatrafficUnicastLocatorList.clear();
    builtin.initialPeersList.clear();
    builtin.metatrafficUnicastLocatorList.push_back(udp_locator(own));
    builtin.initialPeersList.push_back(udp_locator(own));
    for (const auto& peer : peers) builtin.initialPeersList.push_back(udp_locator(parse_ipv4(peer, "peer")));
  }
  qos.transport().user_transports.push_back(udp);
}

}  // namespace

void apply_security(const BusSecurity& security, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  if (!security.insecure && !effective_discovery_servers(security.discovery_servers).empty())
    // Seen with Fast DDS 2.9.1: a secured server asserts in SecurityManager::encode_rtps_message under RTPS
    // protection, and without it no client's builtin endpoints match the server's (authentication through a
    // discovery server arrived in Fast DDS 2.10). Refused, rather than a participant that never matches anyone.
    throw SecurityConfigError("a discovery server cannot be used on a secured bus with this Fast DDS (2.9): "
                              "discovery servers need --insecure (docs/deployment.md); a secured bus across hosts "
                              "uses --udp-interface with --peer");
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
