"""recipes: what re-encodes a shape under any recipe, and a job's options

A collection's config may name a descriptor recipe (``vhks.recipe``). Each shape
keeps a boundary sample and its word-free parts beside its volume sample, so a
re-index can compose any recipe's vectors without describing again; a re-index
job records the recipe it switches to in ``jobs.options``. Existing rows keep
NULL there: their collections keep the recipe ``bag``.

Revision ID: 0005
Revises: 0004
Create Date: 2026-12-16 07:00:00
"""

from collections.abc import Sequence

import sqlalchemy as sa

from alembic import op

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


def downgrade() -> None:
    with op.batch_alter_table("jobs") as batch:
        batch.drop_column("options")
    with op.batch_alter_table("features") as batch:
        batch.drop_column("parts")
        batch.drop_column("boundary_size")
        batch.drop_column("boundary_weights")
        batch.drop_column("boundary_descriptors")
