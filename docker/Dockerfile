# The vhks service, as `make serve` runs it: migrate, then `vhks serve`.
# The same image runs Dask workers (`dask worker ...`) in docker/compose.cluster.yaml.
#   docker build -f docker/Dockerfile -t vhks .
#   docker run -p 8000:8000 -v vhks-var:/app/var vhks
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    VHKS_DATA_DIR=/app/var

WORKDIR /app
COPY pyproject.toml README.md alembic.ini ./
COPY vhks ./vhks
COPY service ./service
COPY alembic ./alembic
RUN pip install -e '.[service,cluster,postgres]'
# compile the 8-bit code scan into numba's cache now, not at the first large index
RUN python -c "from service.quantized import warm_up; warm_up()"

VOLUME ["/app/var"]
EXPOSE 8000
HEALTHCHECK --interval=30s --timeout=5s --start-period=30s \
    CMD python -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/readyz')"
CMD ["sh", "-c", "alembic upgrade head && exec vhks serve --host 0.0.0.0 --port 8000"]
