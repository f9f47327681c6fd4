"""``python -m hil.views.roc_live``: the live ROC command (the same options as ``semantic-lookout roc``)."""
import sys

from .command import main

sys.exit(main())
