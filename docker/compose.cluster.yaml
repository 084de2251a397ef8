# docker compose -f docker/compose.cluster.yaml up --build --scale dask-worker=4
# PostgreSQL, a Dask scheduler and workers, two API replicas sharing the database and the
# mesh folder, and nginx in front of them on http://127.0.0.1:8000.
# Start-up order (docs/service/cluster.md): database, scheduler, workers, replicas, proxy.
x-vhks: &vhks
  build:
    context: ..
    dockerfile: docker/Dockerfile
  environment: &vhks-env
    VHKS_DATABASE_URL: postgresql+psycopg://vhks:vhks@postgres:5432/vhks
    VHKS_BLOB_STORE: /shared/blobs
    VHKS_EXECUTOR: dask
    VHKS_DASK_SCHEDULER: tcp://dask-scheduler:8786
    # VHKS_API_KEY: change-me
  volumes:
    - vhks-blobs:/shared/blobs
  depends_on:
    postgres:
      condition: service_healthy
    dask-scheduler:
      condition: service_started
  restart: unless-stopped

services:
  postgres:
    image: postgres:16
    environment:
      POSTGRES_USER: vhks
      POSTGRES_PASSWORD: vhks
      POSTGRES_DB: vhks
    volumes:
      - vhks-postgres:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "vhks"]
      interval: 2s
      retries: 30
    restart: unless-stopped

  dask-scheduler:
    <<: *vhks
    environment: {}
    volumes: []
    depends_on: []
    command: ["dask", "scheduler", "--port", "8786", "--no-dashboard"]
    healthcheck:
      disable: true

  dask-worker:
    <<: *vhks
    environment:
      # the statistical profiler samples every task thread each 10 ms: off for CPU-bound jobs
      DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED: "False"
    volumes: []
    depends_on: [dask-scheduler]
    # one thread per worker process; the tasks carry their meshes, so no volume is needed
    command: ["dask", "worker", "tcp://dask-scheduler:8786", "--nthreads", "1",
              "--memory-limit", "4GiB", "--no-dashboard"]
    healthcheck:
      disable: true
    deploy:
      replicas: 2

  api-1:
    <<: *vhks
  api-2:
    <<: *vhks

  proxy:
    image: nginx:1.27
    ports:
      - "127.0.0.1:8000:8000"
    volumes:
      - ./nginx.cluster.conf:/etc/nginx/conf.d/default.conf:ro
    depends_on: [api-1, api-2]
    restart: unless-stopped

volumes:
  vhks-postgres:
  vhks-blobs:
