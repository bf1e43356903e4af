// Publisher and Subscription over Cyclone's C API: one DDS topic and one writer or reader each, with ROS 2's names
// (names.hpp) and QoS mapping (dds_qos.hpp). A subscription waits on a read condition in its own waitset.
#include <dds/dds.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "dds_qos.hpp"
#include "endpoint_impl.hpp"
#include "huygens/nodes/names.hpp"
#include "huygens/nodes/publisher.hpp"
#include "huygens/nodes/subscription.hpp"

namespace huygens::nodes::detail {
namespace {

/// How often the WaitFor* loops look at the match counts [s].
constexpr double kMatchPoll_s = 0.005;
const std::string kNoTopic;

enum class Kind { kWriter, kReader };

Status open_endpoint(Kind kind, const Participant& participant, const std::string& topic, const Qos& qos,
                     const TypeSupport& type, std::unique_ptr<EndpointImpl>* out) {
  const char* what = kind == Kind::kWriter ? "publisher" : "subscription";
  if (!participant.is_open()) return Status::BadInput(std::string(what) + " on '" + topic + "': participant not open");
  if (Status s = validate_topic_name(topic); !s.ok()) return s;
  std::string error;
  if (!qos.IsValid(&error)) return Status::BadInput(std::string(what) + " on '" + topic + "': " + error);
  if (dds_type_name(type.ros_type) != type.descriptor->m_typename) {  // the IDL's modules and the struct disagree
    return Status::NoSolution(std::string(type.ros_type) + ": the IDL declares " + type.descriptor->m_typename);
  }
  auto impl = std::make_unique<EndpointImpl>();
  impl->participant = participant.impl();
  impl->type = &type;
  impl->topic_name = topic;
  const std::string dds_topic = dds_topic_name(topic);
  impl->topic = dds_create_topic(impl->participant->participant, type.descriptor, dds_topic.c_str(), nullptr, nullptr);
  if (impl->topic < 0) {
    const dds_return_t rc = impl->topic;
    impl->topic = 0;
    return Status::NoSolution("DDS topic " + dds_topic + " of type " + type.descriptor->m_typename + ": " +
                              dds_error(rc));
  }
  const DdsQos dds_qos = to_dds_qos(qos);
  impl->endpoint = kind == Kind::kWriter
                       ? dds_create_writer(impl->participant->participant, impl->topic, dds_qos.get(), nullptr)
                       : dds_create_reader(impl->participant->participant, impl->topic, dds_qos.get(), nullptr);
  if (impl->endpoint < 0) {
    const dds_return_t rc = impl->endpoint;
    impl->endpoint = 0;
    return Status::NoSolution(std::string(what) + " on " + dds_topic + ": " + dds_error(rc));
  }
  if (kind == Kind::kReader) {
    impl->readcondition = dds_create_readcondition(impl->endpoint, DDS_ANY_STATE);
    impl->waitset = dds_create_waitset(impl->participant->participant);
    if (impl->readcondition < 0 || impl->waitset < 0 || dds_waitset_attach(impl->waitset, impl->readcondition, 0) < 0) {
      if (impl->waitset < 0) impl->waitset = 0;
      return Status::NoSolution(std::string(what) + " on " + dds_topic + ": could not make its wait set");
    }
  }
  *out = std::move(impl);
  return Status::Ok();
}

std::string entity_name(dds_entity_t topic, bool type_name) {
  char buf[512];
  const dds_return_t rc =
      type_name ? dds_get_type_name(topic, buf, sizeof(buf)) : dds_get_name(topic, buf, sizeof(buf));
  return rc < 0 ? std::string() : std::string(buf);
}

/// Polls `count_now` until it reaches `count` or the deadline.
template <class F>
bool wait_for_count(int count, const Deadline& deadline, F count_now) {
  for (;;) {
    if (count_now() >= count) return true;
    if (deadline.expired()) return false;
    std::this_thread::sleep_for(std::chrono::duration<double>(std::min(kMatchPoll_s, deadline.remaining_s())));
  }
}

}  // namespace

// ---- Publisher ----

PublisherBase::PublisherBase() = default;
PublisherBase::~PublisherBase() = default;
PublisherBase::PublisherBase(PublisherBase&&) noexcept = default;
PublisherBase& PublisherBase::operator=(PublisherBase&&) noexcept = default;

void PublisherBase::Close() { impl_.reset(); }
const std::string& PublisherBase::topic_name() const { return impl_ ? impl_->topic_name : kNoTopic; }
std::string PublisherBase::dds_topic_name() const { return impl_ ? entity_name(impl_->topic, false) : ""; }
std::string PublisherBase::dds_type_name() const { return impl_ ? entity_name(impl_->topic, true) : ""; }

int PublisherBase::matched_subscriptions() const {
  dds_publication_matched_status_t st;
  if (!impl_ || dds_get_publication_matched_status(impl_->endpoint, &st) < 0) return 0;
  return static_cast<int>(st.current_count);
}

bool PublisherBase::WaitForSubscriptions(int count, const Deadline& deadline) const {
  return wait_for_count(count, deadline, [this] { return matched_subscriptions(); });
}

Status PublisherBase::OpenUntyped(const Participant& participant, const std::string& topic, const Qos& qos,
                                  const TypeSupport& type) {
  Close();
  return open_endpoint(Kind::kWriter, participant, topic, qos, type, &impl_);
}

Status PublisherBase::PublishUntyped(const void* message) {
  if (!impl_) return Status::BadInput("publish: publisher not open");
  const dds_return_t rc = impl_->type->write(impl_->endpoint, message);
  if (rc == DDS_RETCODE_BAD_PARAMETER) {
    return Status::BadInput("publish on " + impl_->topic_name + ": a sequence is longer than 2^32 - 1");
  }
  if (rc < 0) return Status::NoSolution("publish on " + impl_->topic_name + ": " + dds_error(rc));
  return Status::Ok();
}

// ---- Subscription ----

SubscriptionBase::SubscriptionBase() = default;
SubscriptionBase::~SubscriptionBase() = default;
SubscriptionBase::SubscriptionBase(SubscriptionBase&&) noexcept = default;
SubscriptionBase& SubscriptionBase::operator=(SubscriptionBase&&) noexcept = default;

void SubscriptionBase::Close() { impl_.reset(); }
const std::string& SubscriptionBase::topic_name() const { return impl_ ? impl_->topic_name : kNoTopic; }
std::string SubscriptionBase::dds_topic_name() const { return impl_ ? entity_name(impl_->topic, false) : ""; }
std::string SubscriptionBase::dds_type_name() const { return impl_ ? entity_name(impl_->topic, true) : ""; }

int SubscriptionBase::matched_publications() const {
  dds_subscription_matched_status_t st;
  if (!impl_ || dds_get_subscription_matched_status(impl_->endpoint, &st) < 0) return 0;
  return static_cast<int>(st.current_count);
}

int SubscriptionBase::alive_publications() const {
  dds_liveliness_changed_status_t st;
  if (!impl_ || dds_get_liveliness_changed_status(impl_->endpoint, &st) < 0) return 0;
  return static_cast<int>(st.alive_count);
}

bool SubscriptionBase::WaitForPublications(int count, const Deadline& deadline) const {
  return wait_for_count(count, deadline, [this] { return matched_publications(); });
}

bool SubscriptionBase::Wait(const Deadline& deadline) const {
  if (!impl_) return false;
  for (;;) {
    const double slice_s = std::min(kWaitSlice_s, deadline.remaining_s());
    if (dds_waitset_wait(impl_->waitset, nullptr, 0, to_dds_duration(slice_s)) > 0) return true;
    if (deadline.expired()) return false;
  }
}

Status SubscriptionBase::OpenUntyped(const Participant& participant, const std::string& topic, const Qos& qos,
                                     const TypeSupport& type) {
  Close();
  return open_endpoint(Kind::kReader, participant, topic, qos, type, &impl_);
}

bool SubscriptionBase::TakeUntyped(void* message, SampleInfo* info) {
  if (!impl_) return false;
  for (;;) {
    void* samples[1] = {nullptr};  // null: Cyclone lends the sample
    dds_sample_info_t si;
    const dds_return_t n = dds_take(impl_->endpoint, samples, &si, 1, 1);
    if (n <= 0) return false;
    const bool valid = si.valid_data;  // false: a lifecycle notification (a writer left), no data
    if (valid) {
      impl_->type->read(samples[0], message);
      if (info) *info = {static_cast<double>(si.source_timestamp) * 1e-9, si.publication_handle};
    }
    dds_return_loan(impl_->endpoint, samples, n);
    if (valid) return true;
  }
}

}  // namespace huygens::nodes::detail
