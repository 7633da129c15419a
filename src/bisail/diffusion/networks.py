"""Build a denoiser network from its config (one place that knows every architecture)."""

from __future__ import annotations

from bisail.core.errors import ConfigError
from bisail.diffusion.configuration_bmp import BMPConfig
from bisail.diffusion.denoiser import DenoisingNetwork
from bisail.diffusion.modeling_bmp import BMPTransformer
from bisail.diffusion.modeling_unet1d import TemporalUNet1D
from bisail.diffusion.modeling_variants import DecoderOnlyTransformer, EncoderDecoderTransformer


def build_network(config: BMPConfig) -> DenoisingNetwork:
    config.validate()
    builders: dict[str, type[DenoisingNetwork]] = {
        "transformer_encoder": BMPTransformer,
        "transformer_decoder": DecoderOnlyTransformer,
        "transformer_encoder_decoder": EncoderDecoderTransformer,
        "unet1d": TemporalUNet1D,
    }
    if config.architecture not in builders:
        raise ConfigError(f"architecture '{config.architecture}': expected one of {', '.join(builders)}")
    return builders[config.architecture](config)
