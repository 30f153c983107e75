#pragma once

#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deltaseek/greedy_route.h"
#include "deltaseek/travel_costs.h"

namespace deltaseek {

// What every planner is given (reference-pipeline §9): the viewpoints, where each one's
// base is (a site of `costs`), the planner's model of what each viewpoint sees, the
// start and the budget. Planners see only the nominal model.
struct PlanningProblem {
    // V of target e (rows) from viewpoint v (columns), on the nominal model; read by
    // planners that score views (deviation-seeking), may be null for the others.
    const Eigen::MatrixXd* visibility = nullptr;
    std::vector<int> viewpoint_site;  // per viewpoint: its base, an index into costs
    const TravelCosts* costs = nullptr;
    Eigen::Vector2d start = Eigen::Vector2d::Zero();  // costs.from_point(start)
    double budget = 25.0;                             // metres, the start leg included
    // Tie order: where candidates score equal, the lower rank wins. Empty: index order
    // (viewpoint index for deviation-seeking, site index for the others). Otherwise a
    // permutation of the viewpoints (deviation-seeking) or of the sites (the others).
    std::vector<int> tie_rank;
};

// Expected outcomes are statuses, not exceptions or bare empty routes.
enum class PlanStatus {
    kPlanned,            // at least one station
    kStartUnreachable,   // no site can be reached from the start
    kNothingAffordable,  // sites are reachable, none within the budget
    kNothingToGain,  // affordable sites exist, none adds anything (no gain, no new cell)
};
const char* to_string(PlanStatus status);  // "planned", "start unreachable", ...

struct PlanResult {
    PlanStatus status = PlanStatus::kPlanned;
    RouteResult route;  // stations in visiting order; empty unless kPlanned
    // Planner-specific figures ("goal_site" of goal-directed, "revealed_cells" of
    // frontier), by name.
    std::map<std::string, double> info;
};

// A route planner in the spirit of OMPL's Planner: a problem in, a route and a status
// out, parameters by name. solve() is const and thread-safe.
class Planner {
  public:
    virtual ~Planner() = default;

    virtual std::string name() const = 0;
    // Solves `problem`. ArgumentError for an ill-formed problem (sizes that disagree,
    // a missing visibility matrix, a non-finite value, a budget < 0).
    virtual PlanResult solve(const PlanningProblem& problem) const = 0;

    // Parameters by name, with their defaults from reference-pipeline §9.
    std::vector<std::string> parameter_names() const;
    double parameter(const std::string& name) const;  // ArgumentError when unknown
    // ArgumentError when unknown or outside its range ("prior: must be in (0, 1)").
    void set_parameter(const std::string& name, double value);

  protected:
    struct Parameter {
        double value = 0.0;
        double min = 0.0;  // allowed range, inclusive unless open_min / open_max
        double max = 0.0;
        bool open_min = false;
        bool open_max = false;
    };
    void declare(const std::string& name, Parameter parameter);
    double value(const std::string& name) const { return parameters_.at(name).value; }

  private:
    std::map<std::string, Parameter> parameters_;
    std::vector<std::string> order_;  // declaration order
};

// "deviation-seeking", "coverage", "frontier", "goal-directed": the paper's greedy
// planner and the reference's three baselines.
const std::vector<std::string>& planner_names();
// ArgumentError "planner: unknown 'x' (known: deviation-seeking, coverage, ...)".
std::unique_ptr<Planner> make_planner(const std::string& name);
// The same, with deviation-seeking's parameters taken from `route` (prior, gain and step
// floors, ramp; not the budget, which is the problem's); the other planners ignore it.
std::unique_ptr<Planner> make_planner(const std::string& name, const RouteOptions& route);

// The distinct base positions of `viewpoint_xy` in first-appearance order, and each
// viewpoint's index among them: the sites of a PlanningProblem.
struct ViewpointSites {
    std::vector<Eigen::Vector2d> sites;
    std::vector<int> viewpoint_site;
};
ViewpointSites viewpoint_sites(std::span<const Eigen::Vector2d> viewpoint_xy);

}  // namespace deltaseek
