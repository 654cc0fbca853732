# Inference and filtering binaries come with the inference issue.
