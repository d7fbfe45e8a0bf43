// SPDX-License-Identifier: Apache-2.0
#include "pawprint/runtime/scheduler.hpp"

#include <chrono>
#include <stdexcept>

#include "pawprint/core/errors.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/runtime/floor_check.hpp"
#include "pawprint/runtime/self_occlusion.hpp"

namespace pawprint {

Scheduler::Scheduler(Pipeline& pipeline, Clock& clock) : pipeline_(pipeline), clock_(clock) {
  if (pipeline.backend() == nullptr) {
    throw PluginError("the scheduler needs a backend: add `backend: { plugin: ... }` to " +
                      pipeline.config_file().string());
  }
  if (pipeline.behavior() == nullptr) {
    throw PluginError("the scheduler needs a behaviour: add `behavior: { plugin: ... }` to " +
                      pipeline.config_file().string());
  }
  instances_ = pipeline.instances();
  // With a robot description, mapping gets the live view: head-chain camera pose and the floor of
  // the current stance.
  if (auto robot = pipeline.robot()) {
    view_geometry_ = [robot](const SensorSnapshot& sensors, const CameraFrame& frame) {
      return std::optional<ViewGeometry>(view_geometry(*robot, sensors.joint_rad, frame.head));
    };
    // The floor check judges shapes through the camera model where the mapper does not map.
    camera_model_ = std::make_unique<CameraModelMapper>(robot->camera().intrinsics());
  }
}

const StageInstance& Scheduler::instance_of(const std::string& stage) const {
  for (const auto& i : instances_) {
    if (i.stage == stage) return i;
  }
  throw std::logic_error("Scheduler: no instance of stage " + stage);
}

void Scheduler::fault(const StageInstance& where, const std::string& what) {
  status_ = BehaviorStatus::failed;
  pipeline_.events().plugin_fault(Fault{where.stage, where.instance, where.plugin, what});
  pipeline_.events().behavior_finished(status_);
}

BehaviorStatus Scheduler::tick() {
  if (status_ != BehaviorStatus::running) return status_;
  if (!pipeline_.active()) {
    try {
      pipeline_.activate();
    } catch (const std::exception& e) {
      fault(instances_.front(), std::string("activation failed: ") + e.what());
      return status_;
    }
  }
  const auto wall_start = std::chrono::steady_clock::now();
  const double t = clock_.now_s();
  const double period = pipeline_.scheduler().period_s;
  EventBus& events = pipeline_.events();
  RobotBackend& backend = *pipeline_.backend();
  const StageInstance& backend_instance = instance_of(RobotBackend::kStage);

  // 1. Sensors.
  SensorSnapshot sensors;
  try {
    sensors = backend.read();
    events.sensors_updated(sensors);
  } catch (const std::exception& e) {
    fault(backend_instance, e.what());
    return status_;
  }

  // 2. Perception, at camera rate.
  perception_ = Perception{};
  try {
    frame_ = backend.grab_frame();
  } catch (const std::exception& e) {
    fault(backend_instance, e.what());
    return status_;
  }
  if (frame_) {
    perception_.frame = &*frame_;
    events.frame_captured(*frame_);
    if (Detector* detector = pipeline_.detector()) {
      try {
        // With a robot description, every detector's marks are checked for self-occlusion in
        // one place: its accepted pixels against the robot's silhouette, its box against the
        // image border.
        if (auto robot = pipeline_.robot()) {
          perception_.detections =
              detect_with_self_occlusion(*detector, *frame_, *robot, sensors.joint_rad);
        } else {
          perception_.detections = detector->detect(*frame_, nullptr);
        }
      } catch (const std::exception& e) {
        fault(instance_of(Detector::kStage), e.what());
        return status_;
      }
      const FloorMapper* mapper = pipeline_.mapper();
      std::optional<ViewGeometry> view;
      try {
        if (mapper != nullptr && view_geometry_ && !perception_.detections.empty()) {
          view = view_geometry_(sensors, *frame_);
        }
        // With a mark model, every detection is held to it on the floor in one place
        // (floor_check.hpp); the rejected ones are kept apart, with the reason.
        if (const MarkModel* mark = pipeline_.mark_model(); mark != nullptr && view) {
          std::vector<Detection> plausible;
          for (Detection& d : perception_.detections) {
            check_on_floor(d, frame_->image, *mapper, *view, *mark, camera_model_.get());
            (d.floor.plausible ? plausible : perception_.rejected).push_back(std::move(d));
          }
          perception_.detections = std::move(plausible);
        }
      } catch (const std::exception& e) {
        fault(instance_of(FloorMapper::kStage), e.what());
        return status_;
      }
      events.marks_detected(perception_.detections, *frame_);
      if (!perception_.detections.empty()) {
        frames_without_mark_ = 0;
        if (!mark_visible_) {
          mark_visible_ = true;
          events.mark_seen(perception_.detections.front());
        }
      } else if (mark_visible_ &&
                 ++frames_without_mark_ >= pipeline_.scheduler().mark_lost_after_frames) {
        mark_visible_ = false;
        events.mark_lost();
      }
      if (view && !perception_.detections.empty()) {
        try {
          const Detection& best = perception_.detections.front();
          perception_.target = mapper->to_floor(best.centre_px, *view);
          if (perception_.target->ok()) events.target_mapped(*perception_.target, best);
        } catch (const std::exception& e) {
          fault(instance_of(FloorMapper::kStage), e.what());
          return status_;
        }
      }
    }
  }

  // 3. Behaviour, composing the joint command (one producer per joint).
  JointCommandBuilder command;
  TickContext context{tick_, t, period, sensors, perception_, command, pipeline_};
  try {
    status_ = pipeline_.behavior()->tick(context);
  } catch (const std::exception& e) {
    fault(instance_of(Behavior::kStage), e.what());
    return status_;
  }

  // 4. Write, then let the robot run to the next tick.
  try {
    if (!command.command().empty()) {
      backend.write(command.command());
      events.joint_command_sent(command.command());
    }
    backend.advance_to(t + period);
  } catch (const std::exception& e) {
    fault(backend_instance, e.what());
    return status_;
  }
  const double duration =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  clock_.sleep_until(t + period);
  events.tick_completed(TickStats{tick_, t, duration, duration > period});
  ++tick_;
  if (status_ != BehaviorStatus::running) events.behavior_finished(status_);
  return status_;
}

BehaviorStatus Scheduler::run_for(std::uint64_t ticks) {
  for (std::uint64_t i = 0; i < ticks && status_ == BehaviorStatus::running; ++i) tick();
  return status_;
}

BehaviorStatus Scheduler::run_until(const std::function<bool()>& done, std::uint64_t max_ticks) {
  for (std::uint64_t i = 0; i < max_ticks && status_ == BehaviorStatus::running; ++i) {
    tick();
    if (done()) break;
  }
  return status_;
}

}  // namespace pawprint
