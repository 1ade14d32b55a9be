derivative: {kind: magic}
