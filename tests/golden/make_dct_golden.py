#!/usr/bin/python3
"""Golden values for the DCT-domain predictor (Arch::dct): tiny networks with
random weights (LayerNorm's included), run by PyTorch on fixed inputs. The
reference pads the window with its last frame and takes the full DCT of the
padded sequence (relative to its last frame, or as it is: "absolute"), then
keeps the horizon's frames of the inverse. Run with
Debian's python3 + python3-torch:

  /usr/bin/python3 tests/golden/make_dct_golden.py > tests/golden/dct_tiny.json
"""
import json
import math

import torch


def dct_basis(n):
    """Orthonormal DCT-II: row k, column t."""
    rows = []
    for k in range(n):
        scale = math.sqrt((1.0 if k == 0 else 2.0) / n)
        rows.append([scale * math.cos(math.pi * (2 * t + 1) * k / (2 * n)) for t in range(n)])
    return torch.tensor(rows, dtype=torch.float64)


class Block(torch.nn.Module):
    def __init__(self, features, n):
        super().__init__()
        self.temporal = torch.nn.Linear(n, n)
        self.norm = torch.nn.LayerNorm(features)

    def forward(self, c):  # [B, N, F]
        return c + self.norm(self.temporal(c.transpose(1, 2)).transpose(1, 2))


class Net(torch.nn.Module):
    def __init__(self, features, observed, horizon, blocks, absolute):
        super().__init__()
        self.observed, self.horizon, self.absolute = observed, horizon, absolute
        self.fc_in = torch.nn.Linear(features, features)
        self.blocks = torch.nn.ModuleList([Block(features, observed + horizon) for _ in range(blocks)])
        self.fc_out = torch.nn.Linear(features, features)
        self.register_buffer("basis", dct_basis(observed + horizon).float())

    def forward(self, x):  # [B, T, F] -> [B, H, F]
        last = x[:, -1:]
        padded = torch.cat([x, last.expand(-1, self.horizon, -1)], 1)
        if not self.absolute:
            padded = padded - last
        c = self.fc_in(self.basis @ padded)
        for b in self.blocks:
            c = b(c)
        y = self.basis.t() @ self.fc_out(c)
        return (y + last)[:, self.observed:]


def main():
    torch.manual_seed(4321)
    cases = []
    for features, observed, horizon, blocks, absolute in ((5, 6, 4, 2, False), (3, 1, 2, 1, False),
                                                          (4, 10, 25, 3, False), (4, 10, 25, 3, True)):
        net = Net(features, observed, horizon, blocks, absolute).eval()
        with torch.no_grad():
            for name, p in net.named_parameters():
                p.copy_(torch.randn_like(p) * 0.3)
        x = torch.rand(1, observed, features)
        with torch.no_grad():
            y = net(x)
        cases.append({
            "features": features, "observed": observed, "horizon": horizon, "blocks": blocks, "absolute": absolute,
            "input": x.flatten().tolist(), "output": y.flatten().tolist(),
            "tensors": {k: v.flatten().tolist() for k, v in net.named_parameters()},
        })
    print(json.dumps({"made_by": "tests/golden/make_dct_golden.py", "torch": torch.__version__, "cases": cases}))


if __name__ == "__main__":
    main()
