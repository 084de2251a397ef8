"""vhks service: shape search over HTTP.

The web layer of vhks. It holds no numerics of its own: meshes are described by
:func:`vhks.describe` in worker processes (:mod:`service.jobs`), bags are ranked
by a faiss L1 index (:mod:`service.index`), and the database is the source of
truth (:mod:`service.db`). :func:`service.app.create_app` builds the ASGI app.
"""
