"""The vocabulary a collection encodes its bags with, stored in its row."""

from __future__ import annotations

import io

from service.db.models import Collection
from service.states import CollectionState
from vhks.bof import Vocabulary


def default_vocabulary_bytes() -> bytes:
    """The vocabulary shipped with vhks, as ``.npz`` bytes."""
    buffer = io.BytesIO()
    Vocabulary.default().save(buffer)
    return buffer.getvalue()


def vocabulary_info(blob: bytes, source: str) -> dict:
    """JSON-ready description of a vocabulary's ``.npz`` bytes."""
    words = Vocabulary.load(io.BytesIO(blob))
    return {
        "source": source,
        "words": int(words.words_.shape[0]),
        "descriptor_dim": int(words.words_.shape[1]),
        "sigma": float(words.sigma_),
        "log": bool(words.log),
    }


def install_vocabulary(collection: Collection, blob: bytes, source: str) -> None:
    """Store words in a collection and mark it ready.

    The collection keeps its own copy, so a later release with other default
    words never mixes encodings inside one collection.
    """
    collection.vocabulary = blob
    collection.vocabulary_info = vocabulary_info(blob, source)
    collection.state = CollectionState.READY


def install_default_vocabulary(collection: Collection) -> None:
    """Copy the shipped vocabulary into a collection and mark it ready."""
    install_vocabulary(collection, default_vocabulary_bytes(), "default")
