#pragma once
// SIGINT and SIGTERM ask a long run to stop: the run loop notices between
// chunks of steps, writes a checkpoint and exits cleanly.
namespace triax::stage {

void install_stop_handlers();
bool stop_requested();
// For tests: raise the flag as a signal would.
void request_stop();
void clear_stop_request();

}  // namespace triax::stage
