#!/usr/bin/python3
"""The same BOGRU in Python PyTorch (Debian python3-torch), for
bench/generator_bench: prints 'train_step_s X' and 'generate_fps Y'.
usage: generator_bench.py FEATURES HIDDEN LAYERS BATCH FRAMES THREADS GEN_FRAMES"""
import sys
import time

import torch


class Net(torch.nn.Module):
    def __init__(self, features, hidden, layers, dropout):
        super().__init__()
        self.gru = torch.nn.GRU(features, hidden, num_layers=layers, batch_first=True,
                                dropout=dropout if layers > 1 else 0.0)
        self.drop = torch.nn.Dropout(dropout)
        self.dense = torch.nn.Linear(hidden, features)

    def forward(self, x, h=None):
        out, h = self.gru(x, h)
        return torch.relu(self.dense(self.drop(out[:, -1]))), h


def main():
    f, hidden, layers, batch, frames, threads, gen = (int(v) for v in sys.argv[1:8])
    torch.set_num_threads(threads)
    torch.manual_seed(1)
    net = Net(f, hidden, layers, 0.5)
    opt = torch.optim.Adam(net.parameters(), lr=1e-3, weight_decay=1e-5)
    x, y = torch.rand(batch, frames, f), torch.rand(batch, f)
    best = 1e30
    for r in range(6):
        t0 = time.perf_counter()
        opt.zero_grad()
        loss = torch.nn.functional.mse_loss(net(x)[0], y)
        loss.backward()
        opt.step()
        t = time.perf_counter() - t0
        if r > 0:
            best = min(best, t)
    print(f"train_step_s {best:.6f}")
    net.eval()
    with torch.no_grad():
        y, h = net(torch.rand(1, 1, f))
        t0 = time.perf_counter()
        for _ in range(gen):
            y, h = net(y.unsqueeze(1), h)
        print(f"generate_fps {gen / (time.perf_counter() - t0):.1f}")


if __name__ == "__main__":
    main()
