#include "fdcc_controllers/tool_service.h"

namespace fdcc_controllers {

ToolService::ToolService(const ros::NodeHandle& nh, Run run) : nh_(nh), run_(std::move(run)) {
  nh_.setCallbackQueue(&queue_);
  server_ = nh_.advertiseService("identify_tool", &ToolService::on_call, this);
  spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
  spinner_->start();
}

ToolService::~ToolService() {
  server_.shutdown();
  spinner_->stop();  // joins the thread, after a running call returns
}

bool ToolService::on_call(std_srvs::Trigger::Request& /*req*/, std_srvs::Trigger::Response& res) {
  res.success = run_(res.message);
  return true;
}

}  // namespace fdcc_controllers
