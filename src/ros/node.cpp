// The airet_ros node's services and topics: a thin layer over the bridge's core. Every request
// is answered; a bad one (unknown name, wrong task) gets ok=false and the reason, never a dropped
// call or a crash.
#include "airet/ros/node.hpp"

#include <chrono>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include <actionlib/server/simple_action_server.h>
#include <airet_msgs/Decision.h>
#include <airet_msgs/GetKnowledge.h>
#include <airet_msgs/KnowledgeChange.h>
#include <airet_msgs/Reason.h>
#include <airet_msgs/ReportFault.h>
#include <airet_msgs/ReportRepair.h>
#include <airet_msgs/RunMissionAction.h>
#include <airet_msgs/SetKnowledge.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include "conversions.hpp"

namespace airet::ros {

namespace {

// Runs `body`; an airet::Error (or any exception) becomes ok=false with its message and kind.
template <typename Response, typename Body>
bool answer(Response& response, Body body, std::string* kind = nullptr) {
  try {
    body();
    response.ok = true;
  } catch (const airet::Error& e) {
    response.ok = false;
    response.error = e.what();
    if (kind) *kind = e.kind();
  } catch (const std::exception& e) {
    response.ok = false;
    response.error = e.what();
    if (kind) *kind = "error";
  }
  if (!response.ok) ROS_WARN_STREAM("airet: refused: " << response.error);
  return true;  // the call itself succeeded: the response says whether the request did
}

}  // namespace

struct AiretNode::Impl {
  using MissionServer = actionlib::SimpleActionServer<airet_msgs::RunMissionAction>;

  Impl(::ros::NodeHandle nh_, const NodeOptions& options_, std::shared_ptr<Preloaded> preloaded)
      : nh(std::move(nh_)),
        options(options_),
        started(std::chrono::steady_clock::now()),
        core(options.core, std::move(preloaded)),
        loaded(std::chrono::steady_clock::now()) {
    decisions = nh.advertise<airet_msgs::Decision>(options.decision_topic, options.queue_size);
    changes =
        nh.advertise<airet_msgs::KnowledgeChange>(options.knowledge_topic, options.queue_size);
    core.on_update([this](const KnowledgeUpdate& u) { publish_change(u); });
    faults = nh.subscribe(options.fault_topic, options.queue_size, &Impl::on_fault, this);
    services.push_back(nh.advertiseService("report_fault", &Impl::on_report_fault, this));
    services.push_back(nh.advertiseService("report_repair", &Impl::on_report_repair, this));
    services.push_back(nh.advertiseService("get_knowledge", &Impl::on_get_knowledge, this));
    services.push_back(nh.advertiseService("set_knowledge", &Impl::on_set_knowledge, this));
    // Missions run on the action server's own thread; the core takes turns with the services.
    missions = std::make_unique<MissionServer>(
        nh, "run_mission", [this](const auto& goal) { run_mission(goal); }, false);
    missions->start();
    // Last: clients wait for ~reason to know that the node is ready.
    services.push_back(nh.advertiseService("reason", &Impl::on_reason, this));
    advertised = std::chrono::steady_clock::now();
  }

  bool on_reason(airet_msgs::Reason::Request& req, airet_msgs::Reason::Response& res) {
    return answer(
        res,
        [&] {
          const auto doc =
              core.reason({req.robot, req.task, req.object, req.target, req.working, req.failed});
          res.actions = actions_from_json(doc);
          res.idle_prior = doc.at("idle").at("prior").get<double>();
          res.elapsed_us = doc.at("elapsed_us").get<double>();
          publish_decision(doc, res.actions);
        },
        &res.error_kind);
  }

  bool on_report_fault(airet_msgs::ReportFault::Request& req,
                       airet_msgs::ReportFault::Response& res) {
    return answer(res, [&] { res.version = core.report_fault(req.component, req.out_of_service); });
  }

  bool on_report_repair(airet_msgs::ReportRepair::Request& req,
                        airet_msgs::ReportRepair::Response& res) {
    return answer(res, [&] { res.version = core.report_repair(req.component); });
  }

  bool on_get_knowledge(airet_msgs::GetKnowledge::Request& req,
                        airet_msgs::GetKnowledge::Response& res) {
    return answer(res, [&] {
      for (const auto& f : core.facts(req.subject, req.property)) {
        airet_msgs::KnowledgeFact m;
        m.subject = f.subject;
        m.property = f.property;
        m.value = f.value;
        m.inferred = f.inferred;
        res.facts.push_back(std::move(m));
      }
      res.version = core.version();
    });
  }

  bool on_set_knowledge(airet_msgs::SetKnowledge::Request& req,
                        airet_msgs::SetKnowledge::Response& res) {
    return answer(res, [&] {
      res.changed = core.set(req.subject, req.property, req.value, req.add, req.remove);
      res.version = core.version();
    });
  }

  // Fault detection publishes the name of a failed component (thesis §5): a journalled update.
  void on_fault(const std_msgs::String::ConstPtr& msg) {
    try {
      const auto version = core.report_fault(msg->data, false, "fault_topic");
      ROS_INFO_STREAM("airet: fault reported: " << msg->data << " (knowledge version " << version
                                                << ")");
    } catch (const std::exception& e) {
      ROS_ERROR_STREAM("airet: fault report '" << msg->data << "' refused: " << e.what());
    }
  }

  void publish_change(const KnowledgeUpdate& u) {
    airet_msgs::KnowledgeChange m;
    m.stamp = ::ros::Time::now();
    m.version = u.version;
    m.subject = u.subject;
    m.added = u.added;
    m.removed = u.removed;
    m.cause = u.cause;
    changes.publish(m);
  }

  // RunMission: the agent on the ROS robot backend, with this node's reasoner.
  void run_mission(const airet_msgs::RunMissionGoalConstPtr& goal) {
    airet_msgs::RunMissionResult result;
    try {
      MissionRequest request;
      request.tree = goal->tree;
      request.robot = goal->robot;
      request.time_budget_s = goal->timeout_s > 0 ? goal->timeout_s : 300.0;
      request.tick_period_s = options.tick_period_s;
      for (const auto& entry : goal->blackboard) {
        const auto eq = entry.find('=');
        if (eq == std::string::npos || eq == 0)
          throw airet::Error("blackboard entry '" + entry + "' is not key=value", "mission");
        request.blackboard[entry.substr(0, eq)] = entry.substr(eq + 1);
      }
      if (!backend) backend = std::make_unique<RosBackend>(options.robot);
      backend->reset_clock();
      ROS_INFO_STREAM("airet: mission " << request.tree << " for " << request.robot);
      const auto report = core.run_mission(request, *backend, [&](const MissionProgress& p) {
        airet_msgs::RunMissionFeedback f;
        f.status.stamp = ::ros::Time::now();
        f.status.tree = request.tree;
        f.status.status = p.status;
        f.status.ticks = p.ticks;
        f.status.elapsed_s = p.elapsed_s;
        f.status.last_action = p.last_action;
        missions->publishFeedback(f);
        return !missions->isPreemptRequested() && ::ros::ok();
      });
      result.ok = true;
      result.status = report.status;
      result.ticks = report.ticks;
      result.elapsed_s = report.elapsed_s;
      result.actions = report.actions;
      result.report_json = report.report.dump();
      ROS_INFO_STREAM("airet: mission " << report.status << " after " << report.ticks << " ticks, "
                                        << report.elapsed_s << " s");
    } catch (const std::exception& e) {
      result.ok = false;
      result.error = e.what();
      result.status = "FAILURE";
      ROS_WARN_STREAM("airet: mission refused: " << e.what());
      missions->setAborted(result, result.error);
      return;
    }
    if (result.status == "CANCELLED")
      missions->setPreempted(result);
    else
      missions->setSucceeded(result);
  }

  void publish_decision(const nlohmann::ordered_json& doc,
                        const std::vector<airet_msgs::CandidateAction>& actions) {
    if (decisions.getNumSubscribers() == 0) return;  // nobody listens: spare the copy
    airet_msgs::Decision m;
    m.stamp = ::ros::Time::now();
    m.source = "reason";
    const auto& q = doc.at("query");
    m.robot = q.at("robot").get<std::string>();
    m.task = q.at("task").get<std::string>();
    m.object = q.at("object").get<std::string>();
    m.target = q.at("target").is_null() ? "" : q.at("target").get<std::string>();
    if (const auto* best = best_action(actions)) {
      m.chosen = best->id;
      m.chosen_prior = best->prior;
    }
    m.actions = actions;
    m.idle_prior = doc.at("idle").at("prior").get<double>();
    decisions.publish(m);
  }

  ::ros::NodeHandle nh;
  NodeOptions options;
  std::chrono::steady_clock::time_point started;
  Core core;
  std::chrono::steady_clock::time_point loaded, advertised;
  ::ros::Publisher decisions;
  ::ros::Publisher changes;
  ::ros::Subscriber faults;
  std::vector<::ros::ServiceServer> services;
  std::unique_ptr<RosBackend> backend;      // made for the first mission, kept for the next ones
  std::unique_ptr<MissionServer> missions;  // last: stopped first
};

AiretNode::AiretNode(::ros::NodeHandle private_nh, const NodeOptions& options,
                     std::shared_ptr<Preloaded> preloaded)
    : impl_(std::make_unique<Impl>(std::move(private_nh), options, std::move(preloaded))) {}
AiretNode::~AiretNode() = default;

Core& AiretNode::core() {
  return impl_->core;
}

double AiretNode::load_ms() const {
  return std::chrono::duration<double, std::milli>(impl_->loaded - impl_->started).count();
}

double AiretNode::advertise_ms() const {
  return std::chrono::duration<double, std::milli>(impl_->advertised - impl_->loaded).count();
}

}  // namespace airet::ros
