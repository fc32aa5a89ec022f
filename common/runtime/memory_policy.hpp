#pragma once
// Process-wide allocator policy of every service, set before the bus exists.

namespace gnc::runtime {

// Pins glibc's mmap threshold at 128 KiB (its initial value). Checkpoints build and drop buffers of a few hundred
// KiB to a few MiB once a wall second; glibc's *dynamic* threshold rises after the first such free, moving every
// later one onto the heap, where fragmentation keeps the freed memory resident. Measured on the thermal monitor
// in lockstep (20-min window and dwell grid checkpointed each second): 53 MB growing to 69 MB over two simulated
// hours with the dynamic threshold, 36 MB levelling at 38-40 MB with it pinned.
void apply_memory_policy();

}  // namespace gnc::runtime
