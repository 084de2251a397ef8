"""Mixed load on one collection for Locust: searches by vector and by id, uploads, health.

Driven by ``benchmarks/bench_load.py``, which starts the server, seeds the
collection and runs Locust headless; the host and collection come from
``VHKS_LOAD_COLLECTION`` and Locust's ``--host``.
"""

from __future__ import annotations

import json
import os

import numpy as np
import trimesh
from locust import HttpUser, between, events, task

COLLECTION = os.environ.get("VHKS_LOAD_COLLECTION", "load")
BASE = f"/v1/collections/{COLLECTION}"
WORDS = 64
SEEDED = int(os.environ.get("VHKS_LOAD_SEEDED", "8"))
ACCEPTED = os.environ.get("VHKS_LOAD_ACCEPTED", "accepted.json")
"""Where the ids of the shapes accepted during the run are written, to check none is lost."""


@events.init.add_listener
def _start(environment, **_kwargs) -> None:
    environment.accepted = set()


@events.quitting.add_listener
def _save(environment, **_kwargs) -> None:
    with open(ACCEPTED, "w") as handle:
        json.dump(sorted(environment.accepted), handle)


class Integrator(HttpUser):
    """A client of a shape-search product: mostly searches, now and then an upload."""

    wait_time = between(0.0, 0.05)

    def on_start(self) -> None:
        self.rng = np.random.default_rng(abs(hash(self)) % 2**32)

    @task(10)
    def search_by_vector(self) -> None:
        bag = self.rng.random(WORDS)
        self.client.post(f"{BASE}/search", json={"vector": (bag / bag.sum()).tolist(), "k": 10})

    @task(5)
    def search_by_id(self) -> None:
        shape_id = int(self.rng.integers(1, SEEDED + 1))
        with self.client.post(
            f"{BASE}/search", json={"shape_id": shape_id}, name=f"{BASE}/search by id",
            catch_response=True,
        ) as reply:  # fmt: skip
            if reply.status_code in (200, 404, 409):
                reply.success()

    @task(2)
    def list_shapes(self) -> None:
        self.client.get(f"{BASE}/shapes", params={"limit": 20})

    @task(1)
    def upload(self) -> None:
        size = 1 + self.rng.random(3)
        mesh = trimesh.creation.box(size).export(file_type="stl")
        with self.client.post(
            f"{BASE}/shapes", files={"file": ("box.stl", mesh)}, catch_response=True
        ) as reply:
            if reply.status_code in (200, 202):
                reply.success()
                if reply.status_code == 202:
                    self.environment.accepted.add(reply.json()["shape"]["id"])

    @task(1)
    def health(self) -> None:
        self.client.get("/healthz")
