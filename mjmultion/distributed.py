"""Joining or starting Ray for the tools' ``--backend ray`` (evaluation episodes, training environments).

Ray is an optional extra (``pip install .[distributed]``): nothing imports it until a ray backend is
asked for, and then `import_ray` says how to install it. `connect` starts a local Ray instance with
``num_cpus`` CPUs when no address is given (``address="local"``: never a cluster that happens to run
on this machine) and joins the cluster at ``address`` otherwise; the `RaySession` it returns says
whether the connection still reaches the cluster (`RaySession.check`) and ends what it started.

A lost cluster: when the head (its GCS) stops answering, Ray itself ends the driver process after a
minute, whatever it is doing, and actors on nodes still up may go on answering meanwhile. So the
callers probe the cluster every `PROBE_S` seconds and after every actor error, and end the run with
`ClusterLost` (a clear message, the work finished so far kept) before Ray ends it.
"""

from __future__ import annotations

import signal
import socket
import threading
from dataclasses import dataclass

INSTALL_HINT = "pip install .[distributed]"  # the extra, from the repository root
PROBE_S = 2.0  # how often a run checks that its cluster still answers
PROBE_TIMEOUT_S = 10.0  # no answer from the cluster's head within this: the cluster is lost
SHUTDOWN_TIMEOUT_S = 15.0  # ray.shutdown() after a lost head: given up after this
CONNECT_TIMEOUT_S = 5.0  # an address where nothing answers is refused within this (Ray alone waits minutes)


class ClusterLost(RuntimeError):
    """The Ray cluster stopped answering; what finished before is kept."""


def import_ray(error: type[Exception] = RuntimeError):
    """The ray module, or ``error`` saying how to install it."""
    try:
        import ray
    except ImportError:
        raise error(f"the ray backend needs Ray, which is not installed here: {INSTALL_HINT} "
                    "(in the repository, with this environment's pip)") from None
    return ray


@dataclass
class RaySession:
    ray: object  # the module
    initialised: bool  # this session called ray.init (and ends it: a local instance stops, a cluster is left)
    where: str  # for messages: "a local Ray instance (2 CPUs)", "the Ray cluster at HOST:PORT"

    def cpus(self) -> int:
        """The cluster's CPUs now (each worker actor takes one; one that finds none waits for it)."""
        return int(self.ray.cluster_resources().get("CPU", 0))

    def alive(self, timeout: float = PROBE_TIMEOUT_S) -> bool:
        """Whether the cluster's head answers (a node table with a live node) within timeout seconds."""
        answer: list = []

        def ask() -> None:
            try:
                answer.append(any(n.get("Alive") for n in self.ray.nodes()))
            except Exception:  # noqa: BLE001 - any failure to answer is a lost cluster
                answer.append(False)

        # ray.nodes() blocks while the head is gone (until Ray ends the process): ask from a thread
        thread = threading.Thread(target=ask, name="ray-probe", daemon=True)
        thread.start()
        thread.join(timeout)
        return bool(answer and answer[0])

    def check(self, finished: str) -> None:
        """Raise `ClusterLost` (naming where ``finished`` work is kept) unless the cluster answers."""
        if not self.alive():
            raise ClusterLost(f"lost the connection to {self.where}: it did not answer for {PROBE_TIMEOUT_S:.0f} s; "
                              f"{finished}")

    def close(self) -> None:
        """End what `connect` began: stop the local instance, or leave the cluster (which goes on)."""
        if self.initialised:
            # with a lost head, shutting down waits on it for a while: not longer than this
            thread = threading.Thread(target=self.ray.shutdown, name="ray-shutdown", daemon=True)
            thread.start()
            thread.join(SHUTDOWN_TIMEOUT_S)


def connect(address: str | None, num_cpus: int, error: type[Exception] = RuntimeError) -> RaySession:
    """Start a local Ray with ``num_cpus`` CPUs (no address), or join the cluster at ``address``.

    A process already connected to Ray (``ray.init`` called by the caller) keeps its connection.
    Errors a user can cause (no Ray installed, nothing at the address) raise ``error``. The caller's
    SIGTERM handler stays (ray.init installs its own, a plain exit, which would skip the tools'
    interrupt handling: the message, the training's last checkpoint).
    """
    ray = import_ray(error)
    if ray.is_initialized():
        return RaySession(ray, initialised=False, where="the Ray instance this process had joined")
    # restored below (None: not the main thread, or a handler set outside Python, which stays)
    sigterm = signal.getsignal(signal.SIGTERM) if threading.current_thread() is threading.main_thread() else None
    if address:
        _check_reachable(address, error)
        try:
            ray.init(address=address, logging_level="WARNING")
        except (ConnectionError, ValueError, RuntimeError) as err:
            raise error(f"could not join the Ray cluster at {address}: {_one_line(err)}; start one with "
                        "`ray start --head` and pass the address it prints") from None
        finally:
            if sigterm is not None:
                signal.signal(signal.SIGTERM, sigterm)
        return RaySession(ray, initialised=True, where=f"the Ray cluster at {address}")
    try:
        ray.init(address="local", num_cpus=int(num_cpus), include_dashboard=False, logging_level="WARNING")
    finally:
        if sigterm is not None:
            signal.signal(signal.SIGTERM, sigterm)
    return RaySession(ray, initialised=True, where=f"a local Ray instance ({num_cpus} CPUs)")


def _check_reachable(address: str, error: type[Exception]) -> None:
    """Refuse within seconds an address where nothing listens (ray.init would wait for minutes)."""
    if address == "auto":
        return  # the cluster started on this machine (ray start), found by Ray itself
    hostport = address.removeprefix("ray://")
    host, sep, port = hostport.rpartition(":")
    if not sep or not host or not port.isdigit():
        raise error(f"--ray-address {address!r}: give HOST:PORT (e.g. 10.0.0.5:6379, what `ray start --head` "
                    "prints), ray://HOST:PORT or auto")
    try:
        socket.create_connection((host, int(port)), timeout=CONNECT_TIMEOUT_S).close()
    except OSError as err:
        raise error(f"nothing answers at the Ray address {address} ({err}); start the head with "
                    f"`ray start --head --port {port}` there, or check the address") from None


def _one_line(err: BaseException) -> str:
    lines = str(err).strip().splitlines()
    return f"{type(err).__name__}: {lines[0] if lines else ''}".rstrip(": ")
