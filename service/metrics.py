"""Prometheus metrics of one app instance (its own registry, so apps do not clash)."""

from __future__ import annotations

from prometheus_client import CollectorRegistry, Counter, Gauge, Histogram, generate_latest

LATENCY_BUCKETS = (0.001, 0.0025, 0.005, 0.01, 0.02, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5, 10, 30)


class Metrics:
    """Counters, gauges and histograms exposed at ``GET /metrics``."""

    def __init__(self) -> None:
        self.registry = CollectorRegistry()
        self.requests = Counter(
            "vhks_http_requests",
            "HTTP requests by route and status",
            ["method", "route", "status"],
            registry=self.registry,
        )
        self.request_seconds = Histogram(
            "vhks_http_request_seconds",
            "HTTP request latency by route",
            ["method", "route"],
            buckets=LATENCY_BUCKETS,
            registry=self.registry,
        )
        self.jobs_finished = Counter(
            "vhks_jobs_finished", "finished jobs", ["kind", "state"], registry=self.registry
        )
        self.job_seconds = Histogram(
            "vhks_job_seconds",
            "seconds to describe one stored mesh",
            buckets=(0.25, 0.5, 1, 2, 4, 8, 16, 32, 64, 128, 300),
            registry=self.registry,
        )
        self.jobs = Gauge("vhks_jobs", "jobs by state", ["state"], registry=self.registry)
        self.change_lag = Gauge(
            "vhks_change_lag",
            "changes committed by any replica that this replica's indexes do not include yet",
            registry=self.registry,
        )
        self.replicas = Gauge(
            "vhks_replicas", "replicas with a row in the database", registry=self.registry
        )
        self.indexed = Gauge(
            "vhks_indexed_shapes",
            "bags in the search index",
            ["collection"],
            registry=self.registry,
        )

    def render(self) -> bytes:
        """The Prometheus text exposition of every metric."""
        return generate_latest(self.registry)
