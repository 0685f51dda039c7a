// The airet_ros node's services and topics: a thin layer over the bridge's core. Every request
// is answered; a bad one (unknown name, wrong task) gets ok=false and the reason, never a dropped
// call or a crash.
#include "airet/ros/node.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <sstream>
#include <string>
#include <thread>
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
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include "conversions.hpp"
#include "inline_queue.hpp"
#include "trace.hpp"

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
        loaded(std::chrono::steady_clock::now()),
        inline_queue(&reason_queue,
                     [this](const std::function<void()>& run) { return core.run_if_free(run); }),
        trace(options.trace.empty() ? 0 : std::size_t{1} << 20) {
    decisions = nh.advertise<airet_msgs::Decision>(options.decision_topic, options.queue_size);
    changes =
        nh.advertise<airet_msgs::KnowledgeChange>(options.knowledge_topic, options.queue_size);
    core.on_update([this](const KnowledgeUpdate& u) { publish_change(u); });
    faults = nh.subscribe(options.fault_topic, options.queue_size, &Impl::on_fault, this);
    repairs = nh.subscribe(options.repair_topic, options.queue_size, &Impl::on_repair, this);
    services.push_back(nh.advertiseService("report_fault", &Impl::on_report_fault, this));
    services.push_back(nh.advertiseService("report_repair", &Impl::on_report_repair, this));
    services.push_back(nh.advertiseService("get_knowledge", &Impl::on_get_knowledge, this));
    services.push_back(nh.advertiseService("set_knowledge", &Impl::on_set_knowledge, this));
    // Missions run on the action server's own thread; the core takes turns with the services.
    missions = std::make_unique<MissionServer>(
        nh, "run_mission", [this](const auto& goal) { run_mission(goal); }, false);
    missions->start();
    // Last: clients wait for ~reason to know that the node is ready. Its calls do not wait for
    // the spinner (docs/ros.md, "Measurements"): "inline" answers on the thread that read the
    // request (roscpp's poll thread) when the core is free, else on the node's reason thread;
    // "thread" always on the reason thread; "global" on the spinner with everything else.
    ::ros::AdvertiseServiceOptions reason;
    reason.init<airet_msgs::Reason::Request, airet_msgs::Reason::Response>(
        "reason", [this](airet_msgs::Reason::Request& req, airet_msgs::Reason::Response& res) {
          return on_reason(req, res);
        });
    if (options.reason_queue == "inline") reason.callback_queue = &inline_queue;
    if (options.reason_queue == "thread") reason.callback_queue = &reason_queue;
    if (options.reason_queue != "global")
      reason_thread = std::thread([this] {
        while (!stopping) reason_queue.callAvailable(::ros::WallDuration(0.1));
      });
    services.push_back(nh.advertiseService(reason));
    advertised = std::chrono::steady_clock::now();
  }

  ~Impl() {
    services.clear();  // no new call first (an inline one runs on roscpp's poll thread), then stop
    stopping = true;
    if (reason_thread.joinable()) reason_thread.join();
    if (!options.trace.empty() && !trace.write(options.trace))
      ROS_ERROR_STREAM("airet: cannot write the trace " << options.trace);
  }

  // Nothing here waits, logs or builds a JSON document when the query is good: the answer's
  // fields are moved into the response, and a Decision is copied only for a subscriber.
  bool on_reason(airet_msgs::Reason::Request& req, airet_msgs::Reason::Response& res) {
    const auto entered = options.trace.empty() ? 0 : CallTrace::now();
    answer(
        res,
        [&] {
          auto a = core.reason_answer(
              {req.robot, req.task, req.object, req.target, req.working, req.failed});
          res.idle_prior = a.idle_prior;
          res.elapsed_us = a.elapsed_us;
          Asked query{std::move(a.robot), std::move(a.task), std::move(a.object),
                      std::move(a.target)};
          res.actions = actions_from_answer(std::move(a));
          publish_decision(query, res.actions, res.idle_prior);
        },
        &res.error_kind);
    if (entered != 0) trace.record(entered, CallTrace::now());
    return true;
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

  // A repair (or a recovery) reported on the repair topic: the component is healthy again.
  void on_repair(const std_msgs::String::ConstPtr& msg) {
    try {
      const auto version = core.report_repair(msg->data, "repair_topic");
      ROS_INFO_STREAM("airet: repair reported: " << msg->data << " (knowledge version " << version
                                                 << ")");
    } catch (const std::exception& e) {
      ROS_ERROR_STREAM("airet: repair report '" << msg->data << "' refused: " << e.what());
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
        for (const auto& d : p.decisions) publish_mission_decision(request.robot, d);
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

  struct Asked {  // the query as the answer names it
    std::string robot, task, object, target;
  };

  void publish_decision(const Asked& q, const std::vector<airet_msgs::CandidateAction>& actions,
                        double idle_prior) {
    if (decisions.getNumSubscribers() == 0) return;  // nobody listens: spare the copy
    airet_msgs::Decision m;
    m.stamp = ::ros::Time::now();
    m.source = "reason";
    m.robot = q.robot;
    m.task = q.task;
    m.object = q.object;
    m.target = q.target;
    if (const auto* best = best_action(actions)) {
      m.chosen = best->id;
      m.chosen_prior = best->prior;
    }
    m.actions = actions;
    m.idle_prior = idle_prior;
    decisions.publish(m);
  }

  // A decision of a mission's agent (MissionProgress::decisions in core.hpp).
  void publish_mission_decision(const std::string& robot, const nlohmann::ordered_json& d) {
    airet_msgs::Decision m;
    m.stamp = ::ros::Time::now();
    m.source = "mission";
    m.robot = robot;
    m.task = d.value("task", "");
    m.object = d.value("object", "");
    m.target = d.value("target", "");
    m.chosen = d.value("chosen", "");
    m.chosen_prior = d.value("chosen_prior", 0.0);
    m.status = d.value("status", "");
    m.reason = d.value("reason", "");
    if (const auto a = d.find("answer"); a != d.end() && a->is_object()) {
      m.actions = actions_from_json(*a);
      m.idle_prior = a->at("idle").at("prior").get<double>();
    }
    decisions.publish(m);
  }

  ::ros::NodeHandle nh;
  NodeOptions options;
  std::chrono::steady_clock::time_point started;
  Core core;
  std::chrono::steady_clock::time_point loaded, advertised;
  // The reason service's queues (made before the services: a service removes its callbacks
  // from them when it is unadvertised) and the thread that serves reason_queue.
  ::ros::CallbackQueue reason_queue;
  InlineQueue inline_queue;
  std::atomic<bool> stopping{false};
  std::thread reason_thread;
  CallTrace trace;  // of the Reason calls (~trace)
  ::ros::Publisher decisions;
  ::ros::Publisher changes;
  ::ros::Subscriber faults, repairs;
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
