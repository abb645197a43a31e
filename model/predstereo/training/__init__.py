"""Training the selection and confidence trees, and the paper's experiments."""
