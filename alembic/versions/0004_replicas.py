"""replicas: a change log other replicas follow, live replicas, and who runs a job

Several ``vhks serve`` processes may share one database. Each commits the changes
of what searches see to ``changes`` and follows the others' rows; each records
itself in ``replicas`` and its claims in ``jobs.claimed_by``, so the jobs of a
replica that died go back to the queue and no live replica's job does.

Revision ID: 0004
Revises: 0003
Create Date: 2026-12-16 04:10:00
"""

from collections.abc import Sequence

import sqlalchemy as sa

from alembic import op

revision: str = "0004"
down_revision: str | None = "0003"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None


def upgrade() -> None:
    op.create_table(
        "changes",
        sa.Column("id", sa.Integer(), nullable=False),
        sa.Column("collection_id", sa.Integer(), nullable=False),
        sa.Column("shape_id", sa.Integer(), nullable=True),
        sa.Column("origin", sa.String(length=36), nullable=False),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.PrimaryKeyConstraint("id"),
    )
    op.create_table(
        "replicas",
        sa.Column("id", sa.String(length=36), nullable=False),
        sa.Column("host", sa.String(length=255), nullable=False),
        sa.Column("pid", sa.Integer(), nullable=False),
        sa.Column("started_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("seen_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("applied", sa.Integer(), nullable=False),
        sa.PrimaryKeyConstraint("id"),
    )
    with op.batch_alter_table("jobs") as batch:
        batch.add_column(sa.Column("claimed_by", sa.String(length=36), nullable=True))
    op.execute("INSERT INTO id_sequences (name, last) VALUES ('changes', 0)")


def downgrade() -> None:
    op.execute("DELETE FROM id_sequences WHERE name = 'changes'")
    with op.batch_alter_table("jobs") as batch:
        batch.drop_column("claimed_by")
    op.drop_table("replicas")
    op.drop_table("changes")
