# A single-quoted scalar of twelve '' escapes in a row (the YAML parser used
# before libyaml leaked on five or more; LeakSanitizer watches the CLI in the
# sanitizer build), then an error.
name: 'a''''''''''''''''''''''''b'
units: metric
