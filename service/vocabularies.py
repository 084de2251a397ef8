"""The vocabulary a collection encodes its bags with, stored in its row."""

from __future__ import annotations

import io

from service.db.models import Collection
from service.jobs import vocabulary_info
from vhks.bof import Vocabulary


def default_vocabulary_bytes() -> bytes:
    """The vocabulary shipped with vhks, as ``.npz`` bytes."""
    buffer = io.BytesIO()
    Vocabulary.default().save(buffer)
    return buffer.getvalue()


def install_default_vocabulary(collection: Collection) -> None:
    """Copy the shipped vocabulary into a collection and mark it ready.

    The collection keeps its own copy, so a later release with other default
    words never mixes encodings inside one collection.
    """
    blob = default_vocabulary_bytes()
    collection.vocabulary = blob
    collection.vocabulary_info = vocabulary_info(blob, "default")
    collection.state = "ready"
