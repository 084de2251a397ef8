"""recipes: what re-encodes a shape under any recipe, and a job's options

A collection's config may name a descriptor recipe (``vhks.recipe``). Each shape
keeps a boundary sample and its word-free parts beside its volume sample, so a
re-index can compose any recipe's vectors without describing again; a re-index
job records the recipe it switches to in ``jobs.options``. Existing rows keep
NULL there: collections holding shapes keep the recipe ``bag`` (their results do
not change until a re-index names another); collections without a shape (the
``default`` one of a fresh install) take the default recipe, ``combined``.

Revision ID: 0005
Revises: 0004
Create Date: 2026-12-16 07:00:00
"""

from collections.abc import Sequence

import sqlalchemy as sa

from alembic import op

DEFAULT_RECIPE = "combined"
"""The default recipe when this revision was written (a migration does not follow later
defaults)."""

revision: str = "0005"
down_revision: str | None = "0004"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None


def upgrade() -> None:
    with op.batch_alter_table("features") as batch:
        batch.add_column(sa.Column("boundary_descriptors", sa.LargeBinary(), nullable=True))
        batch.add_column(sa.Column("boundary_weights", sa.LargeBinary(), nullable=True))
        batch.add_column(sa.Column("boundary_size", sa.Integer(), nullable=True))
        batch.add_column(sa.Column("parts", sa.JSON(), nullable=True))
    with op.batch_alter_table("jobs") as batch:
        batch.add_column(sa.Column("options", sa.JSON(), nullable=True))
    _empty_collections_take_the_default_recipe()


def _empty_collections_take_the_default_recipe() -> None:
    collections = sa.table("collections", sa.column("id"), sa.column("config", sa.JSON()))
    shapes = sa.table("shapes", sa.column("collection_id"))
    bind = op.get_bind()
    empty = bind.execute(
        sa.select(collections.c.id, collections.c.config).where(
            ~sa.exists().where(shapes.c.collection_id == collections.c.id)
        )
    ).all()
    for collection_id, config in empty:
        if "recipe" not in (config or {}):
            bind.execute(
                collections.update()
                .where(collections.c.id == collection_id)
                .values(config={**(config or {}), "recipe": DEFAULT_RECIPE})
            )


def downgrade() -> None:
    with op.batch_alter_table("jobs") as batch:
        batch.drop_column("options")
    with op.batch_alter_table("features") as batch:
        batch.drop_column("parts")
        batch.drop_column("boundary_size")
        batch.drop_column("boundary_weights")
        batch.drop_column("boundary_descriptors")
