"""Database layer: SQLAlchemy models (:mod:`.models`) and engine/session (:mod:`.session`)."""
