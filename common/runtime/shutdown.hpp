#pragma once
// SIGINT/SIGTERM handling: the handler only sets a flag; the service's loop sees it and returns, so the Bus
// destructor deletes the participant and no /dev/shm segment is left behind.
namespace gnc::runtime {

void install_shutdown_handlers();
bool shutdown_requested();
void request_shutdown();  // e.g. a fatal error in a callback

}  // namespace gnc::runtime
