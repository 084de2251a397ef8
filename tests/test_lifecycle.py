"""The service's domain layer in-process: lifecycle writes, the job contract, the error table."""

from __future__ import annotations

import hashlib
import io
from dataclasses import replace

import numpy as np
import pytest
import trimesh
from sqlalchemy import select

from service.blobs import BlobStore
from service.catalog import Catalog
from service.config import CollectionConfig
from service.db.migrate import upgrade
from service.db.models import Collection, Feature, Job, Shape
from service.db.session import make_engine, make_session_factory
from service.errors import ERRORS, ServiceError, job_failure_status
from service.index import IndexRegistry
from service.lifecycle import Lifecycle
from service.states import CollectionState, JobKind, JobState, ShapeState
from service.tasks import IngestResult, IngestTask, VocabularyResult
from service.uploads import read_upload
from service.vocabularies import default_vocabulary_bytes
from service.worker import JobError, run
from vhks.bof import Vocabulary
from vhks.recipe import GLOBAL_PARTS, get_recipe

SMALL = CollectionConfig(target_voxels=600, k_max=40)
TIMEOUTS = {kind: 60.0 for kind in JobKind} | {JobKind.VOCABULARY: 600.0}
DIM = 64


class Domain:
    """A lifecycle over a fresh SQLite database and blob folder, and what it changed."""

    def __init__(self, folder) -> None:
        url = f"sqlite:///{folder / 'vhks.db'}"
        upgrade(url)
        self.sessions = make_session_factory(make_engine(url))
        self.blobs = BlobStore(folder / "blobs")
        self.indexes = IndexRegistry()
        self.lifecycle = Lifecycle(self.sessions, self.blobs, self.indexes, Catalog(self.sessions))
        self.wakes = 0
        self.lifecycle.on_queued = self._woken

    def _woken(self) -> None:
        self.wakes += 1

    def get(self, model, key):
        with self.sessions() as session:
            return session.get(model, key)

    def words(self, collection: str) -> bytes:
        """The stored words of a collection, as a worker gets them."""
        with self.sessions() as session:
            return session.scalars(
                select(Collection.vocabulary).where(Collection.name == collection)
            ).one()

    def claim(self, limit: int = 10):
        return self.lifecycle.claim(limit, [], TIMEOUTS)


@pytest.fixture
def domain(tmp_path) -> Domain:
    return Domain(tmp_path)


def _stl(mesh: trimesh.Trimesh) -> bytes:
    return mesh.export(file_type="stl")


def _upload(mesh: trimesh.Trimesh, name: str = "box.stl", **fields):
    return read_upload(_stl(mesh), name, None, 2**20, **fields)


def _result(bag: np.ndarray, words: bytes = b"") -> IngestResult:
    sample = np.ones((4, 6), dtype=np.float32)
    return IngestResult(
        bag=bag.astype(np.float32).tobytes(),
        dim=bag.shape[0],
        sample_descriptors=sample.tobytes(),
        sample_weights=np.full(4, 0.25, np.float32).tobytes(),
        sample_size=4,
        descriptor_dim=6,
        thumbnail=b"png",
        view_mesh=b"ply",
        geometry={"faces": 12},
        description={"seconds": 0.5, "voxels": 600},
        vocabulary_sha256=hashlib.sha256(words).hexdigest(),
        recipe=SMALL.recipe,
        boundary_descriptors=(2 * sample).tobytes(),
        boundary_weights=np.ones(4, np.float32).tobytes(),
        boundary_size=4,
        parts={name: [1.0 / size] * size for name, size in GLOBAL_PARTS.items()},
    )


def _bag(seed: int) -> np.ndarray:
    bag = np.random.default_rng(seed).random(DIM)
    return bag / bag.sum()


def test_a_collection_is_created_once_and_ready_with_the_default_words(domain) -> None:
    created = domain.lifecycle.create_collection("parts", SMALL)
    assert created.collection.state == CollectionState.READY
    assert created.counts == {}
    assert created.collection.vocabulary_info["words"] == DIM
    with pytest.raises(ServiceError) as clash:
        domain.lifecycle.create_collection("parts", SMALL)
    assert (clash.value.code, clash.value.status) == ("collection_exists", 409)


def test_an_upload_is_stored_queued_indexed_then_deleted(domain) -> None:
    domain.lifecycle.create_collection("parts", SMALL)
    box = trimesh.creation.box((1.0, 2.0, 3.0))
    accepted = domain.lifecycle.accept("parts", _upload(box, external_id="sku-1"))
    assert accepted.outcome == "created" and domain.wakes == 2
    assert accepted.shape.state == ShapeState.PENDING
    assert accepted.job.state == JobState.QUEUED
    assert domain.blobs.path(accepted.shape.sha256).exists()

    again = domain.lifecycle.accept("parts", _upload(box, name="copy.stl"))
    assert again.outcome == "existing" and again.shape.id == accepted.shape.id
    with pytest.raises(ServiceError) as clash:
        other = trimesh.creation.box((1.0, 1.0, 1.0))
        domain.lifecycle.accept("parts", _upload(other, external_id="sku-1"))
    assert clash.value.code == "external_id_exists"

    (claimed,) = domain.claim()
    assert claimed.kind == JobKind.INGEST and claimed.attempts == 1
    assert isinstance(claimed.task, IngestTask) and claimed.task.timeout_s == 60.0
    assert claimed.task.mesh == domain.blobs.read(accepted.shape.sha256)
    assert domain.get(Job, claimed.job_id).state == JobState.RUNNING
    assert domain.claim() == []  # nothing else is queued

    bag = _bag(0)
    result = _result(bag, domain.words("parts"))
    assert domain.lifecycle.record_ingest(claimed.job_id, result) == JobState.SUCCEEDED
    shape = domain.get(Shape, accepted.shape.id)
    assert shape.state == ShapeState.INDEXED and shape.description["voxels"] == 600
    index = domain.indexes.get(shape.collection_id)
    np.testing.assert_array_equal(index.vector(shape.id), bag.astype(np.float32))

    domain.lifecycle.delete_shape("parts", shape.id)
    assert domain.get(Shape, shape.id) is None
    assert index.vector(shape.id) is None and len(index) == 0
    assert not domain.blobs.path(shape.sha256).exists()
    with pytest.raises(ServiceError) as missing:
        domain.lifecycle.delete_shape("parts", shape.id)
    assert (missing.value.code, missing.value.status) == ("shape_not_found", 404)


def test_a_shape_deleted_while_its_job_runs_never_reaches_the_index(domain) -> None:
    domain.lifecycle.create_collection("parts", SMALL)
    accepted = domain.lifecycle.accept("parts", _upload(trimesh.creation.box((1.0, 2.0, 3.0))))
    (claimed,) = domain.claim()
    domain.lifecycle.delete_shape("parts", accepted.shape.id)
    job = domain.get(Job, claimed.job_id)
    assert job.state == JobState.FAILED and job.error["code"] == "deleted"
    assert domain.lifecycle.record_ingest(claimed.job_id, _result(_bag(1))) is None
    assert domain.indexes.get(accepted.shape.collection_id) is None


def test_a_failed_shape_is_queued_again_when_its_bytes_come_back(domain) -> None:
    domain.lifecycle.create_collection("parts", SMALL)
    upload = _upload(trimesh.creation.box((1.0, 2.0, 3.0)))
    accepted = domain.lifecycle.accept("parts", upload)
    (claimed,) = domain.claim()
    state = domain.lifecycle.record_failure(claimed.job_id, "invalid_mesh", "no solid")
    assert state == JobState.FAILED
    shape = domain.get(Shape, accepted.shape.id)
    assert shape.state == ShapeState.FAILED and shape.error == "no solid"
    assert domain.lifecycle.record_failure(claimed.job_id, "timeout", "late") is None

    again = domain.lifecycle.accept("parts", upload)
    assert again.outcome == "requeued" and again.job.id != claimed.job_id
    assert domain.get(Shape, accepted.shape.id).state == ShapeState.PENDING


def test_a_requeued_job_runs_again_with_one_more_attempt(domain) -> None:
    domain.lifecycle.create_collection("parts", SMALL)
    domain.lifecycle.accept("parts", _upload(trimesh.creation.box((1.0, 2.0, 3.0))))
    (first,) = domain.claim()
    domain.lifecycle.requeue(first.job_id)
    (second,) = domain.claim()
    assert second.job_id == first.job_id and second.attempts == 2
    assert domain.lifecycle.requeue_orphans() == 0  # its own claim, alive
    successor = Lifecycle(domain.sessions, domain.blobs, domain.indexes, Catalog(domain.sessions))
    assert successor.requeue_orphans() == 1  # the first replica left no heartbeat
    assert domain.get(Job, first.job_id).state == JobState.QUEUED
    assert domain.lifecycle.record_failure(first.job_id, "timeout", "late") is None


def test_uploads_wait_for_the_words_and_fail_with_a_collection_whose_words_failed(domain) -> None:
    synthetic = SMALL.model_copy(update={"vocabulary": "synthetic"})
    created = domain.lifecycle.create_collection("trained", synthetic)
    assert created.collection.state == CollectionState.PREPARING
    waiting = domain.lifecycle.accept("trained", _upload(trimesh.creation.box((1.0, 2.0, 3.0))))
    (vocabulary,) = domain.claim()  # the upload waits for the words
    assert vocabulary.kind == JobKind.VOCABULARY and vocabulary.task.timeout_s == 600.0

    domain.lifecycle.record_failure(vocabulary.job_id, "timeout", "too slow")
    assert domain.get(Collection, created.collection.id).state == CollectionState.FAILED
    job = domain.get(Job, waiting.job.id)
    assert job.state == JobState.FAILED and job.error["code"] == "collection_failed"
    assert domain.get(Shape, waiting.shape.id).state == ShapeState.FAILED
    with pytest.raises(ServiceError) as refused:
        domain.lifecycle.accept("trained", _upload(trimesh.creation.icosphere()))
    assert (refused.value.code, refused.value.status) == ("collection_failed", 409)


def test_trained_words_make_the_collection_ready_and_release_its_uploads(domain) -> None:
    synthetic = SMALL.model_copy(update={"vocabulary": "synthetic"})
    created = domain.lifecycle.create_collection("trained", synthetic)
    domain.lifecycle.accept("trained", _upload(trimesh.creation.box((1.0, 2.0, 3.0))))
    (vocabulary,) = domain.claim()
    result = VocabularyResult(default_vocabulary_bytes())
    assert domain.lifecycle.record_vocabulary(vocabulary.job_id, result) == JobState.SUCCEEDED
    collection = domain.get(Collection, created.collection.id)
    assert collection.state == CollectionState.READY
    assert collection.vocabulary_info["source"] == "synthetic"
    (ingest,) = domain.claim()
    assert ingest.kind == JobKind.INGEST


def test_deleting_a_collection_drops_its_index_and_unshared_files(domain) -> None:
    for name in ("a", "b"):
        domain.lifecycle.create_collection(name, SMALL)
    shared = _upload(trimesh.creation.box((1.0, 2.0, 3.0)))
    only_a = _upload(trimesh.creation.icosphere(), name="ball.stl")
    in_a = domain.lifecycle.accept("a", shared)
    domain.lifecycle.accept("b", shared)
    ball = domain.lifecycle.accept("a", only_a)
    for claimed in domain.claim():
        words = claimed.task.vocabulary
        domain.lifecycle.record_ingest(claimed.job_id, _result(_bag(claimed.job_id), words))
    collection_a = in_a.shape.collection_id
    assert len(domain.indexes.get(collection_a)) == 2

    domain.lifecycle.delete_collection("a")
    assert domain.indexes.get(collection_a) is None
    assert domain.blobs.path(in_a.shape.sha256).exists()  # b still holds it
    assert not domain.blobs.path(ball.shape.sha256).exists()
    with pytest.raises(ServiceError) as missing:
        domain.lifecycle.delete_collection("a")
    assert missing.value.code == "collection_not_found"


def test_the_worker_runs_an_ingest_task_and_reports_a_bad_mesh_by_code() -> None:
    box = _stl(trimesh.creation.box((1.0, 2.0, 3.0)))
    task = IngestTask(box, "stl", SMALL.model_dump(), default_vocabulary_bytes(), 64, 60.0)
    result = run(task)
    recipe = get_recipe(SMALL.recipe)
    assert isinstance(result, IngestResult) and result.dim == recipe.dim(DIM)
    assert result.recipe == SMALL.recipe
    # the default recipe weighs the spatial bag, so this ingest kept its eigenvectors for it
    assert "spatial_bag" in recipe.global_parts and set(result.parts) == set(GLOBAL_PARTS)
    # a recipe without it leaves it out
    inout = SMALL.model_copy(update={"recipe": "combined_inout"}).model_dump()
    lean = run(IngestTask(box, "stl", inout, default_vocabulary_bytes(), 64, 60.0))
    assert set(lean.parts) == set(GLOBAL_PARTS) - {"spatial_bag"}
    # the first part is the weighted square root of the volume bag, which sums to 1
    volume_bag = (result.bag_array()[:DIM] / recipe.volume_bag) ** 2
    assert volume_bag.sum() == pytest.approx(1.0, rel=1e-5)
    assert result.sample_size == 64 and result.boundary_size == 64 and result.seconds > 0
    # samples that keep every cell give back the vector the worker composed
    whole = run(replace(task, sample_size=65_536))
    words = Vocabulary.load(io.BytesIO(default_vocabulary_bytes()))
    again = whole.sample(1).vector(recipe, words)
    np.testing.assert_allclose(again, whole.bag_array(), rtol=1e-4, atol=1e-6)
    assert result.thumbnail.startswith(b"\x89PNG")

    with pytest.raises(JobError) as bad:
        run(replace(task, mesh=b"solid nothing\nendsolid nothing\n"))
    assert bad.value.code == "invalid_mesh"


def test_an_ingest_for_a_spatial_recipe_stores_the_spatial_bag_too() -> None:
    config = CollectionConfig(target_voxels=600, k_max=40, recipe="combined_spatial")
    box = _stl(trimesh.creation.box((1.0, 2.0, 3.0)))
    task = IngestTask(box, "stl", config.model_dump(), default_vocabulary_bytes(), 64, 60.0)
    result = run(task)
    recipe = get_recipe("combined_spatial")
    assert set(result.parts) == set(GLOBAL_PARTS) and result.dim == recipe.dim(DIM) == 544
    spatial = np.asarray(result.parts["spatial_bag"])
    assert spatial.min() >= 0 and spatial.sum() == pytest.approx(1.0, abs=1e-5)
    # the vector's last part is the weighted square root of the spatial bag
    np.testing.assert_allclose(
        result.bag_array()[-len(spatial) :], recipe.spatial_bag * np.sqrt(spatial), rtol=1e-5
    )


def test_every_error_code_has_one_status_and_waited_uploads_keep_theirs() -> None:
    assert ServiceError("shape_not_indexed", "pending").status == 409
    assert ServiceError("timeout", "late").status == 504
    assert job_failure_status("timeout") == 422
    assert job_failure_status("internal_error") == 503
    assert job_failure_status(None) == 422
    assert all(400 <= spec.status < 600 for spec in ERRORS.values())
    with pytest.raises(KeyError):
        ServiceError("no_such_code", "?")


def test_a_missing_file_fails_its_job_clearly_and_a_reupload_restores_it(domain) -> None:
    domain.lifecycle.create_collection("parts", SMALL)
    upload = _upload(trimesh.creation.box((1.0, 2.0, 3.0)))
    accepted = domain.lifecycle.accept("parts", upload)
    domain.blobs.delete(accepted.shape.sha256)
    assert domain.claim() == []
    job = domain.get(Job, accepted.job.id)
    assert job.state == JobState.FAILED and job.error["code"] == "mesh_missing"
    assert "/" not in job.error["message"]  # no server path

    again = domain.lifecycle.accept("parts", upload)
    assert again.outcome == "requeued"
    assert domain.blobs.read(accepted.shape.sha256) == upload.data
    (claimed,) = domain.claim()
    assert claimed.task.mesh == upload.data


def test_a_result_encoded_with_words_replaced_meanwhile_is_encoded_again(domain) -> None:
    from service.tasks import ReindexResult
    from vhks.bof import Vocabulary

    domain.lifecycle.create_collection("parts", SMALL)
    domain.lifecycle.accept("parts", _upload(trimesh.creation.box((1.0, 2.0, 3.0))))
    (first,) = domain.claim()
    domain.lifecycle.record_ingest(first.job_id, _result(_bag(0), domain.words("parts")))
    late = domain.lifecycle.accept("parts", _upload(trimesh.creation.icosphere()))
    (ingest,) = domain.claim()  # runs with the default words

    reindex = domain.lifecycle.start_reindex("parts").job
    (claimed,) = domain.claim()
    assert claimed.job_id == reindex.id and len(claimed.task.samples) == 1
    rng = np.random.default_rng(0)
    words = Vocabulary(DIM, seed=0).fit(rng.random((500, 6)) + 0.1)
    buffer = io.BytesIO()
    words.save(buffer)
    recipe = get_recipe(SMALL.recipe)
    bags = {1: _result(_bag(5)).sample(1).vector(recipe, words).tobytes()}
    state = domain.lifecycle.record_reindex(claimed.job_id, ReindexResult(buffer.getvalue(), bags))
    assert state == JobState.SUCCEEDED

    stale = replace(_result(_bag(1)), vocabulary_sha256="old words")
    assert domain.lifecycle.record_ingest(ingest.job_id, stale) == JobState.SUCCEEDED
    index = domain.indexes.get(late.shape.collection_id)
    expected = stale.sample(late.shape.id).vector(recipe, words)
    np.testing.assert_allclose(index.vector(late.shape.id), expected, rtol=1e-6)


def test_a_cancelled_call_is_requeued_and_the_dispatcher_goes_on() -> None:
    from concurrent.futures import Future
    from types import SimpleNamespace

    from service.jobs import JobQueue, _Running

    requeued: list[int] = []
    lifecycle = SimpleNamespace(on_queued=None, requeue=lambda i, charge=True: requeued.append(i))
    queue = JobQueue(None, None, None, lifecycle, None, None)
    cancelled: Future = Future()
    cancelled.cancel()
    queue._running[5] = _Running(SimpleNamespace(job_id=5, kind=JobKind.INGEST), cancelled, 1e18)
    queue._collect()
    assert requeued == [5] and queue._running == {}


def test_a_live_replica_keeps_its_jobs_and_a_silent_one_loses_them(domain) -> None:
    from datetime import timedelta

    from service.db.models import Replica, utcnow
    from service.db.session import transaction
    from service.replicas import ReplicaIdentity

    domain.lifecycle.create_collection("parts", SMALL)
    domain.lifecycle.accept("parts", _upload(trimesh.creation.box((1.0, 2.0, 3.0))))
    elsewhere = ReplicaIdentity(host="another-host", pid=1)
    runner = Lifecycle(domain.sessions, domain.blobs, domain.indexes, Catalog(domain.sessions),
                       elsewhere)  # fmt: skip
    (claimed,) = runner.claim(1, [], TIMEOUTS)
    with transaction(domain.sessions) as session:
        session.add(Replica(id=elsewhere.id, host=elsewhere.host, pid=1, applied=0))
    assert domain.lifecycle.requeue_orphans(lease_s=10) == 0  # seen just now
    assert domain.lifecycle.record_failure(claimed.job_id, "timeout", "not mine") is None
    with transaction(domain.sessions) as session:
        session.get(Replica, elsewhere.id).seen_at = utcnow() - timedelta(seconds=11)
    assert domain.lifecycle.requeue_orphans(lease_s=10) == 1
    assert domain.get(Job, claimed.job_id).state == JobState.QUEUED
    assert domain.get(Replica, elsewhere.id) is None
    assert runner.record_failure(claimed.job_id, "timeout", "too late") is None  # not its claim


def test_a_follower_applies_the_other_replicas_changes_and_what_its_own_failed(domain) -> None:
    from service.replicas import ChangeFollower, ReplicaIdentity

    theirs = IndexRegistry()
    follower = ChangeFollower(domain.sessions, theirs, Catalog(domain.sessions), ReplicaIdentity())
    follower.register()
    domain.lifecycle.create_collection("parts", SMALL)
    accepted = domain.lifecycle.accept("parts", _upload(trimesh.creation.box((1.0, 2.0, 3.0))))
    (claimed,) = domain.claim()
    bag = _bag(3)
    domain.lifecycle.record_ingest(claimed.job_id, _result(bag, domain.words("parts")))
    collection_id, shape_id = claimed.collection_id, accepted.shape.id
    assert follower.step() > 0
    followed = theirs.get(collection_id).vector(shape_id)
    np.testing.assert_array_equal(followed, bag.astype(np.float32))

    # its own change, applied here: skipped; one whose local apply failed: followed
    mine = ChangeFollower(domain.sessions, domain.indexes, Catalog(domain.sessions),
                          domain.lifecycle.me)  # fmt: skip
    mine.applied = follower.applied
    domain.indexes.remove = lambda *_: (_ for _ in ()).throw(RuntimeError("apply failed"))
    with pytest.raises(RuntimeError):
        domain.lifecycle.delete_shape("parts", shape_id)
    del domain.indexes.remove
    assert domain.indexes.get(collection_id).vector(shape_id) is not None  # still searchable
    mine.step()
    follower.step()
    assert domain.indexes.get(collection_id).vector(shape_id) is None
    assert theirs.get(collection_id).vector(shape_id) is None


def _pre_recipe(result: IngestResult) -> IngestResult:
    """A result as shapes described before recipes stored it: the volume sample only."""
    return replace(
        result,
        recipe="bag",
        boundary_descriptors=None,
        boundary_weights=None,
        boundary_size=0,
        parts=None,
    )


def _stored_recipe(domain: Domain, name: str) -> str | None:
    with domain.sessions() as session:
        config = session.scalars(select(Collection.config).where(Collection.name == name)).one()
    return config.get("recipe")


def test_a_recipe_change_describes_old_shapes_again_first_and_keeps_them_searchable(
    domain,
) -> None:
    from service.tasks import ReindexResult

    created = domain.lifecycle.create_collection("old", SMALL.model_copy(update={"recipe": "bag"}))
    with domain.sessions.begin() as session:  # as stored before recipes: no recipe named
        collection = session.get(Collection, created.collection.id)
        collection.config = {k: v for k, v in collection.config.items() if k != "recipe"}
    shapes = []
    for i, mesh in enumerate([trimesh.creation.box(), trimesh.creation.icosphere()]):
        accepted = domain.lifecycle.accept("old", _upload(mesh, f"{i}.stl"))
        (job,) = domain.claim()
        result = replace(_pre_recipe(_result(_bag(i), domain.words("old"))))
        assert domain.lifecycle.record_ingest(job.job_id, result) == JobState.SUCCEEDED
        shapes.append(accepted.shape.id)
    index = domain.indexes.get(created.collection.id)
    assert index.dim == DIM and _stored_recipe(domain, "old") is None

    with pytest.raises(ServiceError) as unknown:
        domain.lifecycle.start_reindex("old", "no-such-recipe")
    assert unknown.value.status == 422
    started = domain.lifecycle.start_reindex("old", "combined")
    assert started.redescribe == 2
    first = domain.claim(limit=1)  # one redescribe runs; the re-index waits for both
    assert [c.kind for c in first] == [JobKind.REDESCRIBE]
    second = domain.claim()
    assert [c.kind for c in second] == [JobKind.REDESCRIBE]  # not the re-index yet
    assert domain.get(Shape, shapes[0]).state == ShapeState.INDEXED
    assert len(index) == 2  # old vectors stay searchable meanwhile

    # one redescribe fails: the shape keeps its state and old vector
    domain.lifecycle.record_failure(second[0].job_id, "timeout", "too slow")
    assert domain.get(Shape, shapes[1]).state == ShapeState.INDEXED
    domain.lifecycle.record_ingest(first[0].job_id, _result(_bag(7), domain.words("old")))
    assert index.dim == DIM  # stored in the collection's recipe until the switch
    # claimable now, but one shape still cannot serve the recipe: it fails, saying so
    assert domain.claim() == []
    failed = domain.get(Job, started.job.id)
    assert failed.state == JobState.FAILED and failed.error["code"] == "recipe_unserved"
    assert _stored_recipe(domain, "old") is None and len(index) == 2

    # again: the failed shape is described again, then the re-index switches the recipe
    again = domain.lifecycle.start_reindex("old", "combined")
    assert again.redescribe == 1
    (redescribe,) = domain.claim()
    domain.lifecycle.record_ingest(redescribe.job_id, _result(_bag(8), domain.words("old")))
    (claimed,) = domain.claim()
    assert claimed.task.recipe == "combined" and len(claimed.task.samples) == 2
    words = Vocabulary.load(io.BytesIO(domain.words("old")))
    recipe = get_recipe("combined")
    vectors = {s.shape_id: s.vector(recipe, words).tobytes() for s in claimed.task.samples}
    result = ReindexResult(domain.words("old"), vectors)
    assert domain.lifecycle.record_reindex(claimed.job_id, result) == JobState.SUCCEEDED
    assert _stored_recipe(domain, "old") == "combined"
    index = domain.indexes.get(created.collection.id)
    assert index.dim == recipe.dim(DIM) and len(index) == 2


def test_an_ingest_after_another_replica_switched_the_recipe_reloads_this_index(domain) -> None:
    created = domain.lifecycle.create_collection(
        "moved", SMALL.model_copy(update={"recipe": "bag"})
    )
    domain.lifecycle.accept("moved", _upload(trimesh.creation.box(), "a.stl"))
    (first,) = domain.claim()
    result = _result(_bag(0), domain.words("moved"))
    domain.lifecycle.record_ingest(first.job_id, replace(result, recipe="bag"))
    assert domain.indexes.get(created.collection.id).dim == DIM
    late = domain.lifecycle.accept("moved", _upload(trimesh.creation.icosphere(), "b.stl"))
    (second,) = domain.claim()

    recipe = get_recipe("combined")  # another replica's re-index lands: new recipe, vectors
    words = Vocabulary.load(io.BytesIO(domain.words("moved")))
    with domain.sessions.begin() as session:
        collection = session.get(Collection, created.collection.id)
        collection.config = {**collection.config, "recipe": "combined"}
        feature = session.scalars(select(Feature)).one()
        feature.bag = result.sample(feature.shape_id).vector(recipe, words).tobytes()
        feature.dim = recipe.dim(DIM)

    ingested = _result(_bag(1), domain.words("moved"))  # a worker's result under the new recipe
    vector = ingested.sample(late.shape.id).vector(recipe, words)
    ingested = replace(ingested, bag=vector.tobytes(), dim=len(vector))
    assert domain.lifecycle.record_ingest(second.job_id, ingested) == JobState.SUCCEEDED
    index = domain.indexes.get(created.collection.id)
    assert index.dim == recipe.dim(DIM) and len(index) == 2
    assert index.vector(late.shape.id) is not None


@pytest.mark.parametrize(
    ("part", "recipe"),
    [
        ("surface_bag", "combined_surface"),
        ("harmonics", "combined_rigid"),
        ("harmonics", "combined_robust"),
        ("d2_inout", "combined_inout"),
        ("spatial_bag", "combined_spatial"),
    ],
)
def test_shapes_described_before_a_part_existed_are_described_again_for_a_recipe_using_it(
    domain, part: str, recipe: str
) -> None:
    created = domain.lifecycle.create_collection(
        "older", SMALL.model_copy(update={"recipe": "combined"})
    )
    for i, mesh in enumerate([trimesh.creation.box(), trimesh.creation.icosphere()]):
        domain.lifecycle.accept("older", _upload(mesh, f"{i}.stl"))
        (job,) = domain.claim()
        result = _result(_bag(i), domain.words("older"))
        if i == 0:  # stored before the part existed
            result = replace(result, parts={k: v for k, v in result.parts.items() if k != part})
        assert domain.lifecycle.record_ingest(job.job_id, result) == JobState.SUCCEEDED
    assert domain.indexes.get(created.collection.id).dim == get_recipe("combined").dim(DIM)
    from service.lifecycle import _unserved

    with domain.sessions() as session:
        assert _unserved(session, created.collection.id, get_recipe("combined")) == []
    started = domain.lifecycle.start_reindex("older", recipe)
    assert started.redescribe == 1
    (redescribe,) = domain.claim()
    assert redescribe.kind == JobKind.REDESCRIBE
    # described for the recipe it is described again for (the spatial bag is computed
    # only for a recipe that weighs it)
    assert redescribe.task.config["recipe"] == recipe
