# rhtamp on docker-compose (v1.29, file format 2.4): build the images and the bus's
# secrets first (`make images secrets`, or `make up`), then `docker-compose up -d`.
# Every service runs from rhtamp:latest with its own command, connects to the router
# as a client over TLS, multicast scouting off, and logs in as itself: each container
# mounts only its own folder of .secrets/ (see docs/decisions/0001-bus-security.md),
# and the router lets each login do only what proto/keys.py grants it.
version: "2.4"

x-bus: &bus
  RHTAMP_ZENOH_MODE: client
  RHTAMP_ZENOH_CONNECT: tls/router:7447
  RHTAMP_NAMESPACE: rhtamp
  RHTAMP_LOG_LEVEL: INFO
  RHTAMP_SECRETS: /run/secrets/rhtamp

x-service: &service
  image: rhtamp:latest
  init: true
  restart: unless-stopped
  environment: *bus
  depends_on:
    router:
      condition: service_healthy
  # Each check is a short Python process that pings the service over the bus; every
  # 10 s keeps their cost on a 2-core host well under a percent per service.
  healthcheck: &health
    interval: 10s
    timeout: 8s
    retries: 3
    start_period: 30s

services:
  router:
    image: rhtamp:latest
    init: true
    restart: unless-stopped
    command: ["python", "-m", "services.router"]
    environment:
      RHTAMP_ZENOH_MODE: router
      RHTAMP_ZENOH_LISTEN: tls/0.0.0.0:7447
      RHTAMP_NAMESPACE: rhtamp
      RHTAMP_LOG_LEVEL: INFO
      # Its certificate, key and users file: logins required, access control on.
      RHTAMP_SECRETS: /run/secrets/rhtamp
    volumes:
      - ./.secrets/router:/run/secrets/rhtamp:ro
    healthcheck:
      <<: *health
      test: ["CMD", "python", "-m", "services.common.healthcheck", "router"]

  task_planner:
    <<: *service
    command: ["python", "-m", "services.task_planner"]
    volumes:
      - ./.secrets/task_planner:/run/secrets/rhtamp:ro
    healthcheck:
      <<: *health
      test: ["CMD", "python", "-m", "services.common.healthcheck", "task_planner"]

  reasoner:
    <<: *service
    scale: 2
    command: ["python", "-m", "services.reasoner"]
    volumes:
      - ./.secrets/reasoner:/run/secrets/rhtamp:ro
    healthcheck:
      <<: *health
      test: ["CMD", "python", "-m", "services.common.healthcheck", "reasoner"]

  motion_planner:
    <<: *service
    scale: 2
    command: ["python", "-m", "services.motion_planner"]
    volumes:
      - ./.secrets/motion_planner:/run/secrets/rhtamp:ro
    healthcheck:
      <<: *health
      test: ["CMD", "python", "-m", "services.common.healthcheck", "motion_planner"]

  simulator:
    <<: *service
    command: ["python", "-m", "services.simulator"]
    volumes:
      - ./.secrets/simulator:/run/secrets/rhtamp:ro
    healthcheck:
      <<: *health
      test: ["CMD", "python", "-m", "services.common.healthcheck", "simulator"]

  executive:
    <<: *service
    command: ["python", "-m", "services.executive"]
    volumes:
      - ./.secrets/executive:/run/secrets/rhtamp:ro
    healthcheck:
      <<: *health
      test: ["CMD", "python", "-m", "services.common.healthcheck", "executive"]

  gateway:
    <<: *service
    command: ["python", "-m", "services.gateway", "--host", "0.0.0.0", "--port", "8000"]
    environment:
      <<: *bus
      RHTAMP_DB: /data/gateway.sqlite3
      # `name:key` lines; `make secrets` starts it with an `admin` key.
      RHTAMP_API_KEYS_FILE: /run/secrets/rhtamp/api-keys
      # The console embeds the viewer at the address the browser reaches it on; the
      # gateway signs links to it with the secret the viewer checks them with.
      RHTAMP_VIEWER_URL: http://localhost:${RHTAMP_VIEWER_PORT:-8080}
      RHTAMP_VIEW_SECRET_FILE: /run/secrets/rhtamp/view-secret
    ports:
      - "${RHTAMP_PORT:-8000}:8000"
    volumes:
      - gateway-data:/data
      - ./.secrets/gateway:/run/secrets/rhtamp:ro
    healthcheck:
      <<: *health
      test: ["CMD", "python", "-m", "services.common.healthcheck", "gateway"]

  viewer:
    <<: *service
    command: ["python", "-m", "services.viewer", "--host", "0.0.0.0", "--port", "8080"]
    environment:
      <<: *bus
      RHTAMP_VIEW_SECRET_FILE: /run/secrets/rhtamp/view-secret
    ports:
      - "${RHTAMP_VIEWER_PORT:-8080}:8080"
    volumes:
      - ./.secrets/viewer:/run/secrets/rhtamp:ro
    healthcheck:
      <<: *health
      test: ["CMD", "python", "-m", "services.common.healthcheck", "viewer"]

volumes:
  gateway-data:
