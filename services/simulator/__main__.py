"""`python -m services.simulator`: run the simulator service until SIGTERM."""

from services.common.runtime import service_cli
from services.simulator.service import WORKERS, main

if __name__ == "__main__":
    service_cli("simulator", main, WORKERS)
