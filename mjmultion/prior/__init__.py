"""The learned map prior (PONI-style potentials of where each goal class lies): features, net, data, training.

See docs/prior.md. `features` (what the prior sees and predicts), `net` (the U-Net, prior files),
`targets` (the potentials and loss masks from a home's geodesics), `data` (explorer episodes and
partial maps, one shard per home), `train` (resumable training, the shipped file's record).
"""
