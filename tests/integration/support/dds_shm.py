"""Fast DDS shared-memory files of one DDS domain in /dev/shm (its port segments and their semaphores): removed by
the tests whose processes run outside the launcher (which sweeps them itself), e.g. a process SIGKILLed before it
could. Standard library only."""
import os
import re


def sweep_domain(domain, shm_dir="/dev/shm"):
    """Removes the domain's port files (RTPS port mapping: 7400 + 250 * domain onwards); returns their names."""
    lo = 7400 + 250 * domain
    removed = []
    for f in os.listdir(shm_dir):
        m = re.fullmatch(r"(sem\.)?fastrtps_port(\d+)(_el)?", f)
        if m and lo <= int(m.group(2)) < lo + 250:
            try:
                os.unlink(os.path.join(shm_dir, f))
                removed.append(f)
            except OSError:
                pass
    return removed
