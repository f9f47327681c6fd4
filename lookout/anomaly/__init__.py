"""The fast anomaly monitor: caption -> text embedding -> distance to nominal experience.

Public API::

    from lookout.anomaly import MiniLMEmbedder, calibrate, AnomalyMonitor, read_captions, NOMINAL_CAPTIONS
    cache = calibrate(read_captions(NOMINAL_CAPTIONS), MiniLMEmbedder())     # alpha = 0.95
    monitor = AnomalyMonitor(cache)
    monitor.score("Thick smoke rises from a boat at the pier.").anomalous
"""
from .captioner import Caption, Captioner, clean_caption
from .embedder import EmbedderUnavailable, HashingEmbedder, MiniLMEmbedder, WordPieceTokenizer, get_embedder
from .monitor import (ANOMALOUS_CAPTIONS, DEFAULT_ALPHA, NOMINAL_CAPTIONS, AnomalyMonitor, AnomalyScore,
                      NominalCache, anomaly_scores, calibrate, leave_one_out_scores, quantile_threshold,
                      read_captions)

__all__ = ["Caption", "Captioner", "clean_caption", "EmbedderUnavailable", "HashingEmbedder", "MiniLMEmbedder",
           "WordPieceTokenizer", "get_embedder", "ANOMALOUS_CAPTIONS", "DEFAULT_ALPHA", "NOMINAL_CAPTIONS",
           "AnomalyMonitor", "AnomalyScore", "NominalCache", "anomaly_scores", "calibrate", "leave_one_out_scores",
           "quantile_threshold", "read_captions"]
