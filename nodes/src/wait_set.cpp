// WaitSet: a Cyclone waitset owned by the library root (so it may hold read conditions of several participants) with
// one guard condition for Wake(). Attach arguments: 0 the guard, i + 1 the i-th subscription.
#include "huygens/nodes/wait_set.hpp"

#include <dds/dds.h>

#include <algorithm>

#include "dds_qos.hpp"
#include "endpoint_impl.hpp"

namespace huygens::nodes {
namespace detail {

struct WaitSetImpl {
  dds_entity_t waitset = 0;
  dds_entity_t guard = 0;
  dds_attach_t attached = 0;

  ~WaitSetImpl() {
    if (waitset > 0) dds_delete(waitset);
    if (guard > 0) dds_delete(guard);
  }
};

}  // namespace detail

WaitSet::WaitSet() : impl_(std::make_unique<detail::WaitSetImpl>()) {
  impl_->waitset = dds_create_waitset(DDS_CYCLONEDDS_HANDLE);
  impl_->guard = dds_create_guardcondition(DDS_CYCLONEDDS_HANDLE);
  if (impl_->waitset > 0 && impl_->guard > 0) dds_waitset_attach(impl_->waitset, impl_->guard, 0);
}

WaitSet::~WaitSet() = default;

Status WaitSet::Attach(const detail::SubscriptionBase& subscription) {
  if (!subscription.impl_) return Status::BadInput("wait set: the subscription is not open");
  if (impl_->waitset <= 0) return Status::NoSolution("wait set: Cyclone DDS could not create it");
  const dds_entity_t rc = subscription.impl_->readcondition;
  const dds_return_t r = dds_waitset_attach(impl_->waitset, rc, impl_->attached + 1);
  if (r < 0) {
    return Status::BadInput("wait set: cannot attach the subscription on " + subscription.topic_name() + ": " +
                            dds_strretcode(r));
  }
  ++impl_->attached;
  return Status::Ok();
}

int WaitSet::Wait(const Deadline& deadline) {
  if (impl_->waitset <= 0) return 0;
  std::vector<dds_attach_t> triggered(static_cast<std::size_t>(impl_->attached) + 1);
  for (;;) {
    const double slice_s = std::min(detail::SubscriptionBase::kWaitSlice_s, deadline.remaining_s());
    const dds_return_t n =
        dds_waitset_wait(impl_->waitset, triggered.data(), triggered.size(), detail::to_dds_duration(slice_s));
    if (n > 0) {
      bool woken = false;
      int with_data = 0;
      for (dds_return_t i = 0; i < std::min<dds_return_t>(n, static_cast<dds_return_t>(triggered.size())); ++i) {
        if (triggered[static_cast<std::size_t>(i)] == 0) {
          woken = true;
        } else {
          ++with_data;
        }
      }
      if (woken) {
        bool was_set = false;
        dds_take_guardcondition(impl_->guard, &was_set);
      }
      return with_data;
    }
    if (deadline.expired()) return 0;
  }
}

void WaitSet::Wake() {
  if (impl_->guard > 0) dds_set_guardcondition(impl_->guard, true);
}

}  // namespace huygens::nodes
