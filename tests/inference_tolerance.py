"""How closely two inference routes of one model may agree on a frame's metrics (cr, cl)."""

FP32 = 1e-4
# OpenVINO infers in bf16 where the CPU has it (Intel AMX, AMD Zen 5's AVX-512 BF16; runtimes.OpenVinoRunner):
# 8 mantissa bits, so a frame's cr moved by up to 0.0018 and cl by 0.0003 against fp32 there (AMD EPYC, family
# 26); 1e-4 holds only where both routes run fp32.
BF16 = 5e-3


def metrics_tolerance(*segmenters) -> float:
    """The tolerance for comparing these segmenters' metrics: bf16's if any of them runs in bf16."""
    precisions = {getattr(s.runner, "precision", "f32") for s in segmenters}
    return BF16 if "bf16" in precisions else FP32
