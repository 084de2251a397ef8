# docker compose -f docker/compose.yaml up --build
# The service on http://127.0.0.1:8000; the database and meshes in the volume `vhks-var`.
services:
  vhks:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    ports:
      - "127.0.0.1:8000:8000"
    environment:
      VHKS_WORKERS: "2"
      # VHKS_API_KEY: change-me
      # VHKS_CORS_ORIGINS: http://localhost:5173
    volumes:
      - vhks-var:/app/var
    restart: unless-stopped

volumes:
  vhks-var:
