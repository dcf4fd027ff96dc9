# rhtamp on Docker Swarm (`docker stack deploy`, compose file format 3.8): the same
# image, commands, health checks and bus security as compose.yaml. Build the image and
# the secrets first (`make images secrets`; see docs/scaling.md), then from the
# repository's root:
#
#   docker swarm init --advertise-addr 127.0.0.1      # once, on the first node
#   docker stack deploy --resolve-image never -c deploy/swarm/stack.yaml rhtamp
#
# One router, which every service on every node dials by name (tls/router:7447): a
# second node needs only `docker swarm join` and the image; it gets its services'
# secrets from the swarm (docs/decisions/0030-swarm.md). The internal services are
# reached by DNS round robin (endpoint_mode: dnsrr) and the gateway is published on
# its node's port (mode: host): the swarm's virtual IPs do not carry traffic in every
# sandbox, and nothing here needs them (each service finds its peers on the bus).
version: "3.8"

x-bus: &bus
  RHTAMP_ZENOH_MODE: client
  RHTAMP_ZENOH_CONNECT: tls/router:7447
  RHTAMP_NAMESPACE: rhtamp
  RHTAMP_LOG_LEVEL: INFO
  RHTAMP_SECRETS: /run/secrets

# Each check is a short Python process that pings the service over the bus.
x-health: &health
  interval: 10s
  timeout: 8s
  retries: 3
  start_period: 30s

# Replace one task at a time, the new one started and healthy before the old one
# stops, so every worker keeps a replica serving through an update.
x-update: &update
  parallelism: 1
  order: start-first
  delay: 5s
  failure_action: rollback
  monitor: 20s

services:
  router:
    image: rhtamp:latest
    init: true
    command: ["python", "-m", "services.router"]
    environment:
      RHTAMP_ZENOH_MODE: router
      RHTAMP_ZENOH_LISTEN: tls/0.0.0.0:7447
      RHTAMP_NAMESPACE: rhtamp
      RHTAMP_LOG_LEVEL: INFO
      RHTAMP_SECRETS: /run/secrets
    secrets:
      - {source: ca, target: ca.pem}
      - {source: router_cert, target: cert.pem}
      - {source: router_key, target: key.pem}
      - {source: router_users, target: users.txt}
      - {source: router_user, target: user}
      - {source: router_password, target: password}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "-m", "services.common.healthcheck", "router"]
    deploy:
      endpoint_mode: dnsrr
      replicas: 1
      placement:
        constraints: ["node.role == manager"]

  task_planner:
    image: rhtamp:latest
    init: true
    command: ["python", "-m", "services.task_planner"]
    environment: *bus
    secrets:
      - {source: ca, target: ca.pem}
      - {source: task_planner_user, target: user}
      - {source: task_planner_password, target: password}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "-m", "services.common.healthcheck", "task_planner"]
    deploy:
      endpoint_mode: dnsrr
      replicas: 1
      update_config: *update
      restart_policy:
        condition: any

  reasoner:
    image: rhtamp:latest
    init: true
    command: ["python", "-m", "services.reasoner"]
    environment: *bus
    secrets:
      - {source: ca, target: ca.pem}
      - {source: reasoner_user, target: user}
      - {source: reasoner_password, target: password}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "-m", "services.common.healthcheck", "reasoner"]
    deploy:
      endpoint_mode: dnsrr
      replicas: 2
      update_config: *update
      restart_policy:
        condition: any

  motion_planner:
    image: rhtamp:latest
    init: true
    command: ["python", "-m", "services.motion_planner"]
    environment: *bus
    secrets:
      - {source: ca, target: ca.pem}
      - {source: motion_planner_user, target: user}
      - {source: motion_planner_password, target: password}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "-m", "services.common.healthcheck", "motion_planner"]
    deploy:
      endpoint_mode: dnsrr
      replicas: 2
      update_config: *update
      restart_policy:
        condition: any

  simulator:
    image: rhtamp:latest
    init: true
    command: ["python", "-m", "services.simulator"]
    environment: *bus
    secrets:
      - {source: ca, target: ca.pem}
      - {source: simulator_user, target: user}
      - {source: simulator_password, target: password}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "-m", "services.common.healthcheck", "simulator"]
    deploy:
      endpoint_mode: dnsrr
      replicas: 2
      update_config: *update
      restart_policy:
        condition: any

  executive:
    image: rhtamp:latest
    init: true
    command: ["python", "-m", "services.executive"]
    environment: *bus
    secrets:
      - {source: ca, target: ca.pem}
      - {source: executive_user, target: user}
      - {source: executive_password, target: password}
    healthcheck:
      <<: *health
      test: ["CMD", "python", "-m", "services.common.healthcheck", "executive"]
    deploy:
      endpoint_mode: dnsrr
      replicas: 2
      update_config: *update
      restart_policy:
        condition: any

  gateway:
    image: rhtamp:latest
    init: true
    command: ["python", "-m", "services.gateway", "--host", "0.0.0.0", "--port", "8000"]
    environment:
      <<: *bus
      RHTAMP_DB: /data/gateway.sqlite3
      RHTAMP_API_KEYS_FILE: /run/secrets/api-keys
      # The viewer runs on the same node (both pinned to a manager), on its own port.
      RHTAMP_VIEWER_URL: http://localhost:${RHTAMP_VIEWER_PORT:-8080}
      RHTAMP_VIEW_SECRET_FILE: /run/secrets/view-secret
    secrets:
      - {source: ca, target: ca.pem}
      - {source: gateway_user, target: user}
      - {source: gateway_password, target: password}
      - {source: gateway_api_keys, target: api-keys}
      - {source: view_secret, target: view-secret}
    ports:
      - target: 8000
        published: "${RHTAMP_PORT:-8000}"
        protocol: tcp
        mode: host
    volumes:
      - gateway-data:/data
    healthcheck:
      <<: *health
      test: ["CMD", "python", "-m", "services.common.healthcheck", "gateway"]
    deploy:
      endpoint_mode: dnsrr
      replicas: 1
      # Its store is a file on its node's volume: the gateway stays on that node.
      placement:
        constraints: ["node.role == manager"]
      restart_policy:
        condition: any

  viewer:
    image: rhtamp:latest
    init: true
    command: ["python", "-m", "services.viewer", "--host", "0.0.0.0", "--port", "8080"]
    environment:
      <<: *bus
      RHTAMP_VIEW_SECRET_FILE: /run/secrets/view-secret
    secrets:
      - {source: ca, target: ca.pem}
      - {source: viewer_user, target: user}
      - {source: viewer_password, target: password}
      - {source: view_secret, target: view-secret}
    ports:
      - target: 8080
        published: "${RHTAMP_VIEWER_PORT:-8080}"
        protocol: tcp
        mode: host
    healthcheck:
      <<: *health
      test: ["CMD", "python", "-m", "services.common.healthcheck", "viewer"]
    deploy:
      endpoint_mode: dnsrr
      replicas: 1
      # Published on its node's port, as the gateway: the console's link names it.
      placement:
        constraints: ["node.role == manager"]
      update_config: *update
      restart_policy:
        condition: any

volumes:
  gateway-data:

# The files `make secrets` writes, as swarm secrets (paths from this file's folder).
secrets:
  ca: {file: ../../.secrets/ca/ca.pem}
  router_cert: {file: ../../.secrets/router/cert.pem}
  router_key: {file: ../../.secrets/router/key.pem}
  router_users: {file: ../../.secrets/router/users.txt}
  router_user: {file: ../../.secrets/router/user}
  router_password: {file: ../../.secrets/router/password}
  task_planner_user: {file: ../../.secrets/task_planner/user}
  task_planner_password: {file: ../../.secrets/task_planner/password}
  reasoner_user: {file: ../../.secrets/reasoner/user}
  reasoner_password: {file: ../../.secrets/reasoner/password}
  motion_planner_user: {file: ../../.secrets/motion_planner/user}
  motion_planner_password: {file: ../../.secrets/motion_planner/password}
  simulator_user: {file: ../../.secrets/simulator/user}
  simulator_password: {file: ../../.secrets/simulator/password}
  executive_user: {file: ../../.secrets/executive/user}
  executive_password: {file: ../../.secrets/executive/password}
  gateway_user: {file: ../../.secrets/gateway/user}
  gateway_password: {file: ../../.secrets/gateway/password}
  gateway_api_keys: {file: ../../.secrets/gateway/api-keys}
  viewer_user: {file: ../../.secrets/viewer/user}
  viewer_password: {file: ../../.secrets/viewer/password}
  view_secret: {file: ../../.secrets/gateway/view-secret}
