"""Learned human-motion priors run in-process from the user's own checkpoints: MDM and MoMask.

Both are re-implemented here for inference only, reading the official on-disk layouts (MDM's
``args.json`` + ``model*.pt``, MoMask's ``checkpoints/t2m/<name>/opt.txt`` + ``model/*.tar``) and
OpenAI's CLIP ViT-B/32 TorchScript archive. Nothing is downloaded. Every module that needs torch
imports it at module level, so importing this package itself costs nothing; the generators
(:mod:`.mdm`, :mod:`.momask`) check for torch first and say how to install it.
"""
