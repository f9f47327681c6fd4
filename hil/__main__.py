import sys

from hil.cli import main

if __name__ == "__main__":    # a spawned worker process imports this module too (the live ROC camera)
    sys.exit(main())
