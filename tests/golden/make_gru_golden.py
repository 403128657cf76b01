#!/usr/bin/python3
"""Golden values for the generator's network: a tiny 2-layer GRU + Dense
(the BOGRU structure) with fixed random weights, run by PyTorch on a fixed
input. Run with Debian's python3 + python3-torch:

  /usr/bin/python3 tests/golden/make_gru_golden.py > tests/golden/gru_tiny.json
"""
import json

import torch


class Net(torch.nn.Module):
    def __init__(self, features, hidden, layers, relu, residual):
        super().__init__()
        self.gru = torch.nn.GRU(features, hidden, num_layers=layers, batch_first=True)
        self.dense = torch.nn.Linear(hidden, features)
        self.relu, self.residual = relu, residual

    def forward(self, x):
        out, _ = self.gru(x)
        y = self.dense(out[:, -1])
        if self.residual:
            y = x[:, -1] + y
        if self.relu:
            y = torch.relu(y)
        return y


def main():
    torch.manual_seed(1234)
    cases = []
    for relu, residual in ((True, False), (False, True)):
        net = Net(5, 7, 2, relu, residual).eval()
        x = torch.rand(1, 6, 5)
        with torch.no_grad():
            y = net(x)
        cases.append({
            "relu": relu, "residual": residual, "features": 5, "hidden": 7, "layers": 2, "frames": 6,
            "input": x.flatten().tolist(), "output": y.flatten().tolist(),
            "tensors": {k: v.flatten().tolist() for k, v in net.state_dict().items()},
        })
    print(json.dumps({"made_by": "tests/golden/make_gru_golden.py", "torch": torch.__version__, "cases": cases}))


if __name__ == "__main__":
    main()
