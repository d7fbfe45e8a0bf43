// SPDX-License-Identifier: Apache-2.0
// Names of enums, images, clocks, joint commands and the plugin base: small pieces of the core.
#include <stdexcept>
#include <thread>

#include "pawprint/core/behavior.hpp"
#include "pawprint/core/clock.hpp"
#include "pawprint/core/enum_names.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/core/image.hpp"
#include "pawprint/core/joint_command.hpp"
#include "pawprint/core/plugin.hpp"
#include "pawprint/core/types.hpp"

namespace pawprint {
namespace {
constexpr std::array<std::string_view, 4> kLegNames{"LF", "RF", "LH", "RH"};
constexpr std::array<std::string_view, kJointCount> kJointNames{
    "head_tilt", "head_pan", "head_nod", "lf_j1",     "lf_j2",    "lf_j3",
    "rf_j1",     "rf_j2",    "rf_j3",    "lh_j1",     "lh_j2",    "lh_j3",
    "rh_j1",     "rh_j2",    "rh_j3",    "tail_tilt", "tail_pan", "mouth"};
constexpr EnumName<MappingStatus> kMappingStatusNames[] = {
    {MappingStatus::ok, "ok"},
    {MappingStatus::above_horizon, "above_horizon"},
    {MappingStatus::out_of_range, "out_of_range"},
    {MappingStatus::outside_image, "outside_image"},
    {MappingStatus::pose_not_calibrated, "pose_not_calibrated"}};
constexpr EnumName<IkStatus> kIkStatusNames[] = {{IkStatus::ok, "ok"},
                                                 {IkStatus::out_of_reach, "out_of_reach"},
                                                 {IkStatus::joint_limit, "joint_limit"}};
constexpr EnumName<BehaviorStatus> kBehaviorStatusNames[] = {
    {BehaviorStatus::running, "running"},
    {BehaviorStatus::succeeded, "succeeded"},
    {BehaviorStatus::failed, "failed"}};
constexpr EnumName<PixelFormat> kPixelFormatNames[] = {{PixelFormat::rgb8, "rgb8"},
                                                       {PixelFormat::ycbcr_ers7, "ycbcr_ers7"},
                                                       {PixelFormat::mono8, "mono8"}};
}  // namespace

std::string_view leg_name(Leg leg) { return kLegNames[static_cast<std::size_t>(leg)]; }

std::optional<Leg> leg_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kLegNames.size(); ++i) {
    if (kLegNames[i] == name) return static_cast<Leg>(i);
  }
  return std::nullopt;
}

std::string_view joint_name(JointId joint) { return kJointNames.at(index_of(joint)); }

std::optional<JointId> joint_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kJointNames.size(); ++i) {
    if (kJointNames[i] == name) return static_cast<JointId>(i);
  }
  return std::nullopt;
}

JointId leg_joint(Leg leg, int index) {
  if (index < 0 || index > 2) throw std::out_of_range("leg_joint: index must be 0, 1 or 2");
  return static_cast<JointId>(index_of(JointId::lf_j1) + 3 * static_cast<std::size_t>(leg) +
                              static_cast<std::size_t>(index));
}

std::string_view mapping_status_name(MappingStatus status) {
  return enum_name(kMappingStatusNames, status);
}

std::string_view ik_status_name(IkStatus status) { return enum_name(kIkStatusNames, status); }

std::string_view behavior_status_name(BehaviorStatus status) {
  return enum_name(kBehaviorStatusNames, status);
}

// --- images -----------------------------------------------------------------------------------

std::string_view pixel_format_name(PixelFormat format) {
  return enum_name(kPixelFormatNames, format);
}

int row_bytes(PixelFormat format, int width) {
  switch (format) {
    case PixelFormat::rgb8:
      return 3 * width;
    case PixelFormat::ycbcr_ers7:
      return 3 * width;
    case PixelFormat::mono8:
      return width;
  }
  return 0;
}

Image Image::make(int width, int height, PixelFormat format) {
  if (width < 0 || height < 0) throw std::invalid_argument("Image::make: negative size");
  Image image;
  image.width = width;
  image.height = height;
  image.format = format;
  image.stride = row_bytes(format, width);
  image.data.assign(static_cast<std::size_t>(image.stride) * height, 0);
  return image;
}

// --- clocks -----------------------------------------------------------------------------------

double RealTimeClock::now_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void RealTimeClock::sleep_until(double t_s) {
  std::this_thread::sleep_until(start_ + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                             std::chrono::duration<double>(t_s)));
}

// --- joint commands ---------------------------------------------------------------------------

bool JointCommand::empty() const { return count() == 0; }

int JointCommand::count() const {
  int n = 0;
  for (const auto& t : target_rad) n += t.has_value() ? 1 : 0;
  return n;
}

void JointCommandBuilder::set(JointId joint, double value_rad, const std::string& producer) {
  std::string& owner = producers_[index_of(joint)];
  if (!owner.empty() && owner != producer) {
    throw PluginError("joint " + std::string(joint_name(joint)) + " was commanded by both '" +
                      owner + "' and '" + producer + "' in one tick");
  }
  owner = producer;
  command_.target_rad[index_of(joint)] = value_rad;
}

void JointCommandBuilder::set_leg(Leg leg, const LegAngles& angles_rad,
                                  const std::string& producer) {
  for (int i = 0; i < 3; ++i) set(leg_joint(leg, i), angles_rad[i], producer);
}

void JointCommandBuilder::set_head(const HeadAngles& head, const std::string& producer) {
  set(JointId::head_tilt, head.tilt_rad, producer);
  set(JointId::head_pan, head.pan_rad, producer);
  set(JointId::head_nod, head.nod_rad, producer);
}

// --- plugin base ------------------------------------------------------------------------------

void Plugin::configure(const ParamSet& params, PluginContext context) {
  context_ = std::move(context);
  on_configure(params);
}

void Plugin::activate() {
  if (active_) return;
  try {
    on_activate();
  } catch (...) {
    connections_.clear();  // a failed activation keeps no connection
    throw;
  }
  active_ = true;
}

void Plugin::deactivate() {
  if (!active_) return;
  active_ = false;
  try {
    on_deactivate();
  } catch (...) {
    connections_.clear();  // dropped even if on_deactivate throws
    throw;
  }
  connections_.clear();  // scoped_connection disconnects on destruction
}

void Plugin::hold(boost::signals2::connection connection) {
  connections_.emplace_back(std::move(connection));
}

}  // namespace pawprint
