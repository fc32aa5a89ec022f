#pragma once
// Test hook for the hang the liveliness lease must catch: a logic loop that stops while the process and its DDS
// threads keep running (SIGSTOP freezes the DDS threads too, so it does not test that path). Off unless the
// environment has GNC_FAULT_INJECTION=hang-on-sigusr2 (the fault tests set it through the launcher); then SIGUSR2
// makes the logic loop stop for good: no events handled, no health, no liveliness assertion.
// With slow-on-sigusr1 in it (the modes are comma-separated), SIGUSR1 toggles a slow logic loop: at most 20 events
// per 100 ms, liveliness and health still on time -- a service alive but slower than the graph (the recorder test).
namespace gnc::runtime {

void install_fault_injection();
bool hang_injected();
bool slow_injected();

}  // namespace gnc::runtime
