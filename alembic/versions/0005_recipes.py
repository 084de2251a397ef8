"""recipes: what re-encodes a shape under any recipe, and a job's options

A collection's config may name a descriptor recipe (``vhks.recipe``). Each shape
keeps a boundary sample and its word-free parts beside its volume sample, so a
re-index can compose any recipe's vectors without describing again; a re-index
job records the recipe it switches to in ``jobs.options``. Existing rows keep
NULL there, and collections keep the recipe ``bag`` (their results do not change
until a re-index names another) — except the ``default`` collection while it holds
no shape (a fresh install), which takes the default recipe, ``combined``.

Downgrading removes the redescribe jobs (the older code knows no such kind). Vectors
of another recipe than ``bag`` stay as they are: re-index such collections with the
older code, which encodes every shape's volume sample into a bag again.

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
    _an_empty_default_takes_the_default_recipe()


def _an_empty_default_takes_the_default_recipe() -> None:
    if op.get_context().as_sql:  # offline SQL: the data step needs to read rows
        return
    collections = sa.table(
        "collections", sa.column("id"), sa.column("name"), sa.column("config", sa.JSON())
    )
    shapes = sa.table("shapes", sa.column("collection_id"))
    bind = op.get_bind()
    empty = bind.execute(
        sa.select(collections.c.id, collections.c.config).where(
            collections.c.name == "default",
            ~sa.exists().where(shapes.c.collection_id == collections.c.id),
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
    op.execute("DELETE FROM jobs WHERE kind = 'redescribe'")
    with op.batch_alter_table("jobs") as batch:
        batch.drop_column("options")
    with op.batch_alter_table("features") as batch:
        batch.drop_column("parts")
        batch.drop_column("boundary_size")
        batch.drop_column("boundary_weights")
        batch.drop_column("boundary_descriptors")
