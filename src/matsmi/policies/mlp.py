"""A plain MLP actor behind the Policy interface: policies trained outside matsmi (BenchMARL).

The policy file (``DIR/policy.pt``, read with ``torch.load(weights_only=True)``) holds only
tensors, numbers, strings, lists and dicts:

| key | value |
| --- | --- |
| ``format`` | ``"matsmi-mlp/1"`` |
| ``layers`` | ``[{"weight": W, "bias": b}, ...]`` input to output; ``W`` is ``[out, in]`` and ``b`` ``[out]`` (``torch.nn.Linear``'s layout), or ``[N, out, in]`` / ``[N, out]`` with one network per agent |
| ``activation`` | between layers: ``"tanh"`` (BenchMARL's default), ``"relu"``, ``"elu"`` or ``"silu"`` |
| ``share_params`` | ``True``: one network for every agent (2-D weights); ``False``: one per agent |
| ``output`` | ``"action"``: the last layer gives the 2 action pre-activations (DDPG actors); ``"loc_scale"``: it gives a Gaussian's loc then scale, 2 each, and the loc is used (PPO, SAC actors) |
| ``squash`` | ``"tanh"``: the deterministic action is ``tanh(pre)``, as TorchRL's ``TanhNormal`` / ``TanhDelta`` on [-1, 1] give it; ``"clamp"``: ``pre`` clamped to [-1, 1] |
| ``config`` | ``{"scenario": ScenarioConfig.to_dict(), "source": {...}}``: the scenario trained on and who trained it |

The action is deterministic (evaluation, docs/design.md: the paired harness scores
noise-free policies) and all agents are evaluated in one batched product per layer.
``examples/benchmarl_train.py`` (``mlp_state``) writes one from a TorchRL ``MultiAgentMLP``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch

from matsmi.errors import DataError

FORMAT = "matsmi-mlp/1"
ACTIVATIONS = {"tanh": torch.tanh, "relu": torch.relu, "elu": torch.nn.functional.elu}
ACTIVATIONS["silu"] = torch.nn.functional.silu
OUTPUTS = {"action": 1, "loc_scale": 2}  # output width per action dimension
SQUASHES = ("tanh", "clamp")
ACTION_DIM = 2


def is_mlp_state(state: Any) -> bool:
    """Whether a loaded policy file claims this format (it is then checked on loading)."""
    return isinstance(state, dict) and state.get("format") == FORMAT


class MLPPolicy:
    """Deterministic MLP actors: act(obs [B, N, obs_dim]) -> actions [B, N, 2] in [-1, 1]."""

    def __init__(
        self,
        layers: list[tuple[torch.Tensor, torch.Tensor]],
        activation: str,
        share_params: bool,
        output: str,
        squash: str,
        name: str,
    ) -> None:
        self.layers = layers
        self.activation = ACTIVATIONS[activation]
        self.share_params = share_params
        self.output = output
        self.squash = squash
        self.name = name
        self.obs_dim = int(layers[0][0].shape[-1])
        self.num_agents = None if share_params else int(layers[0][0].shape[0])

    def reset(self, mask: np.ndarray) -> None:
        """MLP actors are memoryless: nothing to reset."""

    @torch.no_grad()
    def act(self, observations: np.ndarray) -> np.ndarray:
        x = torch.tensor(np.asarray(observations), dtype=torch.float32)  # [B, N, obs_dim]
        last = len(self.layers) - 1
        for k, (weight, bias) in enumerate(self.layers):
            if self.share_params:
                x = torch.nn.functional.linear(x, weight, bias)  # [B, N, out]
            else:
                x = torch.einsum("bni,noi->bno", x, weight) + bias  # [B, N, out]
            if k < last:
                x = self.activation(x)
        pre = x[..., :ACTION_DIM]  # the loc comes first in loc_scale outputs
        action = torch.tanh(pre) if self.squash == "tanh" else pre.clamp(-1.0, 1.0)
        return action.numpy()  # [B, N, 2]


def _fail(name: str, problem: str) -> DataError:
    return DataError(f"policy {name!r} is not a {FORMAT} policy: {problem}")


def _layers(state: dict, name: str, share_params: bool) -> list[tuple[torch.Tensor, torch.Tensor]]:
    raw = state.get("layers")
    if not isinstance(raw, list) or not raw:
        raise _fail(name, "'layers' must be a non-empty list of {'weight', 'bias'} tensors")
    dims = 2 if share_params else 3
    layers = []
    for k, layer in enumerate(raw):
        weight = layer.get("weight") if isinstance(layer, dict) else None
        bias = layer.get("bias") if isinstance(layer, dict) else None
        if not isinstance(weight, torch.Tensor) or not isinstance(bias, torch.Tensor):
            raise _fail(name, f"layer {k} needs tensors 'weight' and 'bias'")
        if weight.dim() != dims or bias.shape != weight.shape[:-1]:
            raise _fail(
                name,
                f"layer {k} has weight {tuple(weight.shape)} and bias {tuple(bias.shape)}; with "
                f"share_params={share_params} a weight is {'[out, in]' if share_params else '[N, out, in]'} "
                "and its bias the weight's shape without the last dimension",
            )
        if k and weight.shape[-1] != layers[-1][0].shape[-2]:
            raise _fail(
                name,
                f"layer {k} takes {weight.shape[-1]} inputs, layer {k - 1} gives "
                f"{layers[-1][0].shape[-2]}",
            )
        if not share_params and weight.shape[0] != raw[0]["weight"].shape[0]:
            raise _fail(
                name, f"layer {k} has {weight.shape[0]} agents, layer 0 {raw[0]['weight'].shape[0]}"
            )
        if not (torch.isfinite(weight).all() and torch.isfinite(bias).all()):
            raise _fail(name, f"layer {k} has non-finite weights")
        layers.append((weight.float(), bias.float()))
    return layers


def load_mlp_policy(state: dict, name: str) -> MLPPolicy:
    """The policy of a loaded ``matsmi-mlp/1`` file; a malformed one is a DataError naming
    what is wrong."""
    if not is_mlp_state(state):
        raise _fail(
            name, f"its 'format' is {state.get('format') if isinstance(state, dict) else None!r}"
        )
    activation, output, squash = state.get("activation"), state.get("output"), state.get("squash")
    share_params = state.get("share_params")
    if activation not in ACTIVATIONS:
        raise _fail(name, f"activation {activation!r} is not one of {', '.join(ACTIVATIONS)}")
    if output not in OUTPUTS:
        raise _fail(name, f"output {output!r} is not one of {', '.join(OUTPUTS)}")
    if squash not in SQUASHES:
        raise _fail(name, f"squash {squash!r} is not one of {', '.join(SQUASHES)}")
    if not isinstance(share_params, bool):
        raise _fail(name, f"share_params must be true or false, got {share_params!r}")
    config = state.get("config")
    if not isinstance(config, dict) or not isinstance(config.get("scenario"), dict):
        raise _fail(name, "'config' must hold the 'scenario' it was trained on")
    layers = _layers(state, name, share_params)
    width = layers[-1][0].shape[-2]
    if width != OUTPUTS[output] * ACTION_DIM:
        raise _fail(
            name,
            f"its last layer gives {width} outputs; output={output!r} needs "
            f"{OUTPUTS[output] * ACTION_DIM}",
        )
    return MLPPolicy(layers, activation, share_params, output, squash, name)
