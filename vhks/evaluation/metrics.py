"""Retrieval metrics as the paper defines them.

With queries ranked against a database by distance, precision P(r) is the
fraction of relevant shapes among the first r retrieved, and the average
precision of a query is the mean of P(r) over the ranks r of its relevant
shapes. With a single relevant shape (the null of a transformed query) this is
1 / rank. mAP is the mean over the queries.
"""

from __future__ import annotations

import numpy as np

from vhks.errors import ConfigError


def average_precision(relevant: np.ndarray) -> float:
    """Average precision of one ranked result list.

    Parameters
    ----------
    relevant : np.ndarray of bool, shape (M,)
        Relevance of the database items in ranked order, nearest first.

    Returns
    -------
    float
        Mean over the relevant items of P(rank); 0 when nothing is relevant.
    """
    relevant = np.asarray(relevant, dtype=bool)
    ranks = np.flatnonzero(relevant) + 1
    if len(ranks) == 0:
        return 0.0
    return float(np.mean(np.arange(1, len(ranks) + 1) / ranks))


def _ranked_relevance(
    distances: np.ndarray, query_labels: np.ndarray, database_labels: np.ndarray
) -> np.ndarray:
    distances = np.asarray(distances, dtype=np.float64)
    query_labels = np.asarray(query_labels)
    database_labels = np.asarray(database_labels)
    if distances.shape != (len(query_labels), len(database_labels)):
        raise ConfigError(
            f"distances of shape {distances.shape} do not match {len(query_labels)} queries "
            f"and {len(database_labels)} database shapes"
        )
    # stable sort: equal distances are ranked by database order
    order = np.argsort(distances, axis=1, kind="stable")
    return database_labels[order] == query_labels[:, None]


def mean_average_precision(
    distances: np.ndarray, query_labels: np.ndarray, database_labels: np.ndarray
) -> float:
    """mAP of queries ranked against a database.

    Parameters
    ----------
    distances : np.ndarray, shape (Q, M)
        Query-to-database distances.
    query_labels : np.ndarray, shape (Q,)
        Label of the relevant database shapes of each query.
    database_labels : np.ndarray, shape (M,)
        Label of each database shape.

    Returns
    -------
    float
        Mean over the queries of their average precision, in [0, 1].
    """
    return float(np.mean(average_precisions(distances, query_labels, database_labels)))


def average_precisions(
    distances: np.ndarray, query_labels: np.ndarray, database_labels: np.ndarray
) -> np.ndarray:
    """Average precision of each query ranked against a database.

    Parameters
    ----------
    distances : np.ndarray, shape (Q, M)
        Query-to-database distances.
    query_labels : np.ndarray, shape (Q,)
        Label of the relevant database shapes of each query.
    database_labels : np.ndarray, shape (M,)
        Label of each database shape.

    Returns
    -------
    np.ndarray, shape (Q,)
        Each query's average precision, in [0, 1].
    """
    relevance = _ranked_relevance(distances, query_labels, database_labels)
    return np.array([average_precision(row) for row in relevance])


def nearest_neighbour_accuracy(
    distances: np.ndarray, query_labels: np.ndarray, database_labels: np.ndarray
) -> float:
    """Fraction of queries whose nearest database shape is relevant."""
    relevance = _ranked_relevance(distances, query_labels, database_labels)
    return float(relevance[:, 0].mean())
