#include "bus/bus.hpp"

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include <unistd.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "paths/data_dir.hpp"

namespace gnc::bus {

std::string default_profiles_path() {
  return paths::data_file("GNC_DDS_PROFILES", "dds/profiles.xml");
}

void report_write_failure(const std::string& topic, std::uint64_t failures_so_far) {
  std::cerr << "gnc-bus: WARNING write to " << topic << " failed (" << failures_so_far << " failed so far)" << std::endl;
}

fdds::DomainParticipant* Bus::create(fdds::DomainParticipantFactory* factory, int domain_id,
                                     const fdds::DomainParticipantQos& qos) {
  // StatusMask::none(): the listener gets the discovery and authentication callbacks only; data callbacks stay
  // with each reader's and writer's own listener.
  return factory->create_participant(domain_id, qos, peer_authentication_.get(), fdds::StatusMask::none());
}

Bus::Bus(const BusOptions& options) : domain_id_(options.domain_id), insecure_(options.security.insecure) {
  if (!insecure_) peer_authentication_ = std::make_unique<PeerAuthentication>();
  // Fast DDS misbehaves on high domain ids (ports collide with the ephemeral range): docs/design.md §15.
  if (options.domain_id < 0 || options.domain_id > 200)
    throw BusError("domain id " + std::to_string(options.domain_id) + " out of range [0, 200]");
  const std::string path = options.profiles_path.empty() ? default_profiles_path() : options.profiles_path;
  if (!std::ifstream(path)) throw BusError(path + ": cannot open DDS profiles file");
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(path) != ReturnCode::RETCODE_OK)
    throw BusError(path + ": cannot load DDS profiles (XML error)");
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile("gnc_participant", qos) != ReturnCode::RETCODE_OK)
    throw BusError(path + ": no participant profile 'gnc_participant'");
  if (!options.participant_name.empty()) qos.name(options.participant_name);
  apply_security(options.security, qos);
  // Participant id from the pid rather than the lowest free one: a service restarted after a SIGKILL would
  // otherwise get its dead predecessor's id, hence its shared-memory port number, while the other processes
  // still hold the dead port open -- samples to the restarted service vanish there. Ports of ids 1..100 stay
  // inside the domain's 250-port range; if the id is taken by a live process, Fast DDS picks one itself.
  // A second participant of the same process (the console's operator participant) starts half the range away.
  if (qos.wire_protocol().participant_id < 0) {
    static std::atomic<int> created_here{0};
    qos.wire_protocol().participant_id = 1 + static_cast<int32_t>((::getpid() + 50 * created_here++) % 100);
    participant_ = create(factory, options.domain_id, qos);
    if (!participant_) qos.wire_protocol().participant_id = -1;
  }
  if (!participant_) participant_ = create(factory, options.domain_id, qos);
  if (!participant_)
    throw BusError("cannot create DDS participant on domain " + std::to_string(options.domain_id) +
                   (options.security.insecure ? std::string()
                                              : " (DDS-Security refused identity '" + options.security.identity +
                                                    "': its certificate, key or signed documents do not verify; "
                                                    "re-run deploy/security/make-pki.sh)"));
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw BusError("cannot create DDS publisher/subscriber");
  }
}

Bus::~Bus() {
  // Deleting the participant releases its shared-memory segments (no /dev/shm leak).
  if (!participant_) return;
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

}  // namespace gnc::bus
