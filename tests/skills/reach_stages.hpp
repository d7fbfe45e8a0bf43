// SPDX-License-Identifier: Apache-2.0
// Reach instances of the real ers7_leg_ik plugin, named like the shipped configs, as the
// StageAccess a skill or the reach zone sees (no detector, no mapper). Shared by the skill tests.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "pawprint/core/behavior.hpp"
#include "pawprint/core/leg_solver.hpp"
#include "pawprint/core/params.hpp"
#include "pawprint/runtime/registry.hpp"
#include "robot_fixture.hpp"

namespace pawprint::test {

class ReachStages final : public StageAccess {
 public:
  /// (instance name, leg) pairs; the default is both front legs, as in configs/reach_mark.yaml.
  explicit ReachStages(std::vector<std::pair<std::string, std::string>> legs = {
                           {"left_front", "LF"}, {"right_front", "RF"}}) {
    for (const auto& [name, leg] : legs) {
      auto s = Registry::instance().create<LegSolver>("ers7_leg_ik");
      ParamSet p;
      p.set("leg", leg, true);
      PluginContext c;
      c.instance = name;
      c.plugin = "ers7_leg_ik";
      c.robot = ers7();
      s->configure(p, c);
      solvers_[name] = std::move(s);
    }
  }
  Detector* detector() const override { return nullptr; }
  const FloorMapper* mapper() const override { return nullptr; }
  const LegSolver* leg_solver(const std::string& instance) const override {
    auto it = solvers_.find(instance);
    return it == solvers_.end() ? nullptr : it->second.get();
  }
  std::vector<std::string> leg_solver_names() const override {
    std::vector<std::string> out;
    for (const auto& [name, s] : solvers_) out.push_back(name);
    return out;
  }

 private:
  std::map<std::string, std::unique_ptr<LegSolver>> solvers_;
};

}  // namespace pawprint::test
