"""What a deploy/gnc-launch run leaves on disk (its captured console, the per-service logs, the pid file) and
polling for a condition while it runs: shared by the launcher (fake services) and graph (real services)
integration tests, which import it through sys.path (see SUPPORT_DIR there). Standard library only."""
import os
import time


def read_text(path):
    """The whole file, undecodable bytes replaced (a service may be killed in the middle of a line)."""
    with open(path, errors="replace") as f:
        return f.read()


def read_service_log(log_dir, name):
    """The launcher's --log-dir log of one service, "" while it does not exist yet."""
    try:
        return read_text(os.path.join(log_dir, name + ".log"))
    except FileNotFoundError:
        return ""


def read_pid_file(path):
    """{service name: pid} from the launcher's --pid-file ("name pid" lines); {} while it is missing or only
    partly written (a line without its pid)."""
    try:
        with open(path) as f:
            return {name: int(pid) for name, pid in (line.split() for line in f if line.strip())}
    except (FileNotFoundError, ValueError):
        return {}


def wait_until(what, predicate, timeout, launcher=None, poll_s=0.1):
    """predicate()'s first truthy value, polled every poll_s; AssertionError once `timeout` wall seconds have
    passed, or as soon as `launcher` (a Popen, optional) has exited, naming `what` was awaited."""
    deadline = time.monotonic() + timeout
    while True:
        value = predicate()
        if value:
            return value
        if launcher is not None and launcher.poll() is not None:
            raise AssertionError(f"the launcher exited ({launcher.returncode}) while waiting for {what}")
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout} s (wall) waiting for {what}")
        time.sleep(poll_s)
