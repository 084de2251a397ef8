"""id_sequences: ids of shapes, jobs and collections are never handed out twice

SQLite without AUTOINCREMENT reuses the id of a deleted last row; a client (or a
cache) that kept that id would then see another shape. The service takes new ids
from this table, which remembers the largest id ever given.

Revision ID: 0003
Revises: 0002
Create Date: 2026-12-16 02:05:00
"""

from collections.abc import Sequence

import sqlalchemy as sa

from alembic import op

revision: str = "0003"
down_revision: str | None = "0002"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None

TABLES = ("collections", "shapes", "jobs")


def upgrade() -> None:
    op.create_table(
        "id_sequences",
        sa.Column("name", sa.String(length=32), nullable=False),
        sa.Column("last", sa.Integer(), nullable=False),
        sa.PrimaryKeyConstraint("name"),
    )
    for table in TABLES:
        op.execute(
            f"INSERT INTO id_sequences (name, last) SELECT '{table}', COALESCE(MAX(id), 0) "
            f"FROM {table}"
        )


def downgrade() -> None:
    op.drop_table("id_sequences")
