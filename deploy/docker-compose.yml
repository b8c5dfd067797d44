# A farm on one Docker host: one evolution server, hinton workers and yars simulators, each scaled
# on its own. Build the image first (from the repository root), then:
#   docker build -f deploy/Dockerfile -t isee:latest .
#   docker-compose -f deploy/docker-compose.yml up -d --scale worker=4 --scale yars=2
#   isee status --server tcp://127.0.0.1:5601 --server-key deploy/keys/evosun.pub --curve-secret deploy/keys/operator.key
# Every endpoint takes only CURVE peers with the keys in deploy/keys (docs/protocols/farm.md §8):
#   isee keygen --out deploy/keys --name evosun --name yars --name worker --name operator
#   sudo chown 10001:10001 deploy/keys/*.key     # the containers run as uid 10001
# Workers reach the server by its service name; each hinton connects to one yars replica (Docker's
# DNS spreads them), and a yars serves many workers at once.
version: "3.8"

services:
  evosun:
    image: isee:latest
    build:
      context: ..
      dockerfile: deploy/Dockerfile
    # A restarted container continues its run (isee-evosun picks --resume once run.db exists).
    command:
      - isee-evosun
      - --run-dir
      - /var/lib/isee/run
      - --config
      - /etc/isee/experiment.yaml
      - --bind
      - tcp://0.0.0.0:5600
      - --control
      - tcp://0.0.0.0:5601
      - --curve-secret
      - /etc/isee-keys/evosun.key
      - --curve-allow
      - /etc/isee-keys/worker.pub
      - --control-allow
      - /etc/isee-keys/operator.pub
    expose:
      - "5600"
    ports:
      # The operator endpoint (CURVE, operator.pub admitted): published on loopback only.
      - "127.0.0.1:5601:5601"
    volumes:
      - run:/var/lib/isee
      - ./config:/etc/isee:ro
      - ./keys:/etc/isee-keys:ro
    # evosun exits 0 when the budget is reached: restart only after a failure.
    restart: on-failure
    # SIGTERM stops at once; the last checkpoint is the previous generation.
    stop_grace_period: 30s

  yars:
    image: isee:latest
    command: [yars, serve, --bind, "tcp://0.0.0.0:5555", --robot, aibo, --threads, "1",
              --curve-secret, /etc/isee-keys/yars.key, --curve-allow, /etc/isee-keys/worker.pub]
    volumes:
      - ./keys:/etc/isee-keys:ro
    expose:
      - "5555"
    restart: unless-stopped
    deploy:
      replicas: 2

  worker:
    image: isee:latest
    # hinton reconnects and retries on its own, so the start order does not matter.
    command: [hinton, worker, --server, "tcp://evosun:5600", --sim, "tcp://yars:5555", --capacity, "128",
              --curve-secret, /etc/isee-keys/worker.key, --server-key, /etc/isee-keys/evosun.pub,
              --sim-key, /etc/isee-keys/yars.pub]
    volumes:
      - ./keys:/etc/isee-keys:ro
    depends_on:
      - evosun
      - yars
    restart: unless-stopped
    deploy:
      replicas: 2

volumes:
  # The run directory (run.db): survives `docker-compose down`, removed only by `down -v`.
  run:
