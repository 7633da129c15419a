"""Motion-prior data generation from a robot description (paper Sec. IV-B, "Data Generation")."""

from bisail.datagen.config import DatagenConfig, DexterityConfig
from bisail.datagen.dexterity import ArmDexterity, DexterityMap, build_dexterity_map
from bisail.datagen.pipeline import REASONS, ChunkGenerator, ChunkResult
from bisail.datagen.run import run_datagen
from bisail.datagen.store import MotionStore

__all__ = [
    "REASONS",
    "ArmDexterity",
    "ChunkGenerator",
    "ChunkResult",
    "DatagenConfig",
    "DexterityConfig",
    "DexterityMap",
    "MotionStore",
    "build_dexterity_map",
    "run_datagen",
]
