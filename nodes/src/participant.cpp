// Participant: the domain id (ROS_DOMAIN_ID), the Cyclone configuration (shipped, CYCLONEDDS_URI or explicit) and the
// DDS participant with ROS 2's participant user data.
//
// A process joins a domain once: Cyclone keeps one domain instance per domain id and process, configured when it is
// created. With the shipped or an explicit configuration huygens creates it (dds_create_domain) and counts its
// participants in `domains()`, deleting it with the last one; with CYCLONEDDS_URI Cyclone creates it implicitly with
// the first participant and deletes it with the last. A second configuration for a domain this process already
// joined is refused rather than silently ignored.
#include <dds/dds.h>

#include <cstdlib>
#include <map>
#include <mutex>

#include "participant_impl.hpp"

namespace huygens::nodes {
namespace detail {
namespace {

struct DomainUse {
  dds_entity_t domain = 0;  ///< ours to delete; 0 when Cyclone created the domain (CYCLONEDDS_URI)
  std::string config_key;   ///< which configuration the domain was created with
  int participants = 0;
};

std::mutex& domains_mutex() {
  static std::mutex m;
  return m;
}
std::map<int, DomainUse>& domains() {
  static std::map<int, DomainUse> d;
  return d;
}

const char* source_name(ConfigSource s) {
  switch (s) {
    case ConfigSource::kShipped:
      return "the shipped configuration";
    case ConfigSource::kEnvironment:
      return "CYCLONEDDS_URI";
    case ConfigSource::kExplicit:
      return "an explicit configuration";
  }
  return "?";
}

/// Counts a participant on `domain_id`, creating the domain with `config` unless Cyclone reads CYCLONEDDS_URI.
Status acquire_domain(int domain_id, ConfigSource source, const std::string& config) {
  const std::string key = std::string(source_name(source)) + ": " + config;
  std::lock_guard<std::mutex> lock(domains_mutex());
  auto it = domains().find(domain_id);
  if (it != domains().end()) {
    if (it->second.config_key != key) {
      return Status::BadInput("domain " + std::to_string(domain_id) + " is already open in this process with " +
                              it->second.config_key.substr(0, it->second.config_key.find(':')) + ", not " +
                              source_name(source));
    }
    ++it->second.participants;
    return Status::Ok();
  }
  DomainUse use{0, key, 1};
  if (source != ConfigSource::kEnvironment) {
    const dds_entity_t d = dds_create_domain(static_cast<dds_domainid_t>(domain_id), config.c_str());
    if (d < 0 && d != DDS_RETCODE_PRECONDITION_NOT_MET) {  // PRECONDITION_NOT_MET: created outside huygens::nodes
      return Status::BadInput("Cyclone DDS refused " + std::string(source_name(source)) + " for domain " +
                              std::to_string(domain_id) + ": " + dds_error(d));
    }
    use.domain = d > 0 ? d : 0;
  }
  domains()[domain_id] = use;
  return Status::Ok();
}

void release_domain(int domain_id) {
  std::lock_guard<std::mutex> lock(domains_mutex());
  auto it = domains().find(domain_id);
  if (it == domains().end()) return;
  if (--it->second.participants > 0) return;
  if (it->second.domain > 0) dds_delete(it->second.domain);
  domains().erase(it);
}

std::string entity_guid(dds_entity_t e) {
  dds_guid_t g;
  if (dds_get_guid(e, &g) != DDS_RETCODE_OK) return "";
  return std::string(reinterpret_cast<const char*>(g.v), sizeof(g.v));
}

}  // namespace

std::string dds_error(dds_return_t rc) { return dds_strretcode(rc); }

ParticipantImpl::~ParticipantImpl() {
  if (participant > 0) dds_delete(participant);
  release_domain(domain_id);
}

}  // namespace detail

Status resolve_domain_id(const std::optional<int>& override_id, const char* ros_domain_id, int* domain_id) {
  long id = kDefaultDomainId;
  std::string from = "the default";
  if (override_id) {
    id = *override_id;
    from = "the domain id option";
  } else if (ros_domain_id != nullptr && ros_domain_id[0] != '\0') {
    const std::string text = ros_domain_id;
    if (text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos) {
      return Status::BadInput("ROS_DOMAIN_ID '" + text + "' is not a decimal integer in [0, " +
                              std::to_string(kMaxDomainId) + "]");
    }
    id = std::stol(text);
    from = "ROS_DOMAIN_ID";
  }
  if (id < 0 || id > kMaxDomainId) {
    return Status::BadInput("domain id " + std::to_string(id) + " (from " + from + ") must be in [0, " +
                            std::to_string(kMaxDomainId) + "]");
  }
  *domain_id = static_cast<int>(id);
  return Status::Ok();
}

bool ParticipantOptions::IsValid(std::string* error) const {
  if (domain_id && (*domain_id < 0 || *domain_id > kMaxDomainId)) {
    if (error)
      *error = "domain id " + std::to_string(*domain_id) + " must be in [0, " + std::to_string(kMaxDomainId) + "]";
    return false;
  }
  if (enclave.empty() || enclave[0] != '/') {
    if (error) *error = "enclave '" + enclave + "' must be absolute (start with '/')";
    return false;
  }
  return true;
}

Participant::Participant() = default;
Participant::~Participant() = default;
Participant::Participant(Participant&&) noexcept = default;
Participant& Participant::operator=(Participant&&) noexcept = default;

Status Participant::Open(const ParticipantOptions& options) {
  Close();
  std::string error;
  if (!options.IsValid(&error)) return Status::BadInput(error);
  auto impl = std::make_shared<detail::ParticipantImpl>();
  if (Status s = resolve_domain_id(options.domain_id, std::getenv("ROS_DOMAIN_ID"), &impl->domain_id); !s.ok()) {
    return s;
  }
  std::string config;
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (!options.cyclone_config.empty()) {
    impl->source = ConfigSource::kExplicit;
    config = options.cyclone_config;
  } else if (uri != nullptr && uri[0] != '\0') {
    impl->source = ConfigSource::kEnvironment;
    config = uri;
  } else {
    impl->source = ConfigSource::kShipped;
    config = shipped_cyclone_config();
  }
  if (Status s = detail::acquire_domain(impl->domain_id, impl->source, config); !s.ok()) return s;

  dds_qos_t* qos = dds_create_qos();
  const std::string user_data = "enclave=" + options.enclave + ";";  // as rmw_cyclonedds' participant
  dds_qset_userdata(qos, user_data.data(), user_data.size());
  impl->participant = dds_create_participant(static_cast<dds_domainid_t>(impl->domain_id), qos, nullptr);
  dds_delete_qos(qos);
  if (impl->participant < 0) {
    const dds_return_t rc = impl->participant;
    impl->participant = 0;
    const std::string m = "Cyclone DDS could not create a participant on domain " + std::to_string(impl->domain_id) +
                          " with " + detail::source_name(impl->source) + ": " + detail::dds_error(rc);
    return impl->source == ConfigSource::kShipped ? Status::NoSolution(m) : Status::BadInput(m);
  }
  impl_ = std::move(impl);
  return Status::Ok();
}

void Participant::Close() { impl_.reset(); }

int Participant::domain_id() const { return impl_ ? impl_->domain_id : -1; }

ConfigSource Participant::config_source() const { return impl_ ? impl_->source : ConfigSource::kShipped; }

std::vector<DiscoveredPublication> Participant::discovered_publications() const {
  std::vector<DiscoveredPublication> out;
  if (!impl_) return out;
  const dds_entity_t reader =
      dds_create_reader(impl_->participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  if (reader < 0) return out;
  const std::string own = detail::entity_guid(impl_->participant);
  constexpr int kBatch = 16;
  for (;;) {
    void* samples[kBatch] = {nullptr};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      const std::string pp(reinterpret_cast<const char*>(e->participant_key.v), sizeof(e->participant_key.v));
      out.push_back({e->topic_name ? e->topic_name : "", e->type_name ? e->type_name : "", pp == own});
    }
    dds_return_loan(reader, samples, n);
    if (n < kBatch) break;
  }
  dds_delete(reader);
  return out;
}

}  // namespace huygens::nodes
