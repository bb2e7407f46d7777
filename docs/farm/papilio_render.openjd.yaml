# papilio as an Open Job Description job (the open format of AWS Deadline
# Cloud): one task per chunk of frames, each rendered into a shared folder.
# Each task reports on stdout as the spec reads it (openjd_status, and
# openjd_progress as its frames reach the disk).
#   openjd-cli run docs/farm/papilio_render.openjd.yaml -p Output=/shared/shot/frame_####.png
specificationVersion: 'jobtemplate-2023-09'
name: papilio render
parameterDefinitions:
  - name: Papilio
    type: STRING
    description: The papilio binary on the workers.
    default: papilio
  - name: Output
    type: STRING
    description: A '#' frame pattern on a folder every worker sees.
  - name: ChunkStarts
    type: STRING
    description: First frame of each chunk, as an OpenJD range (start-end:step).
    default: '0-1200:100'
  - name: ChunkSize
    type: INT
    description: Frames per chunk; the step of ChunkStarts.
    default: 100
  - name: LastFrame
    type: INT
    description: The clip's last frame (1200 for 20 s at 60 fps).
    default: 1200
  - name: RenderArgs
    type: STRING
    description: More render options (--scene F, --size WxH, ...).
    default: ''
steps:
  - name: Render
    parameterSpace:
      taskParameterDefinitions:
        - name: ChunkStart
          type: INT
          range: '{{Param.ChunkStarts}}'
    script:
      actions:
        onRun:
          command: bash
          args: ['{{Task.File.Run}}']
      embeddedFiles:
        - name: Run
          type: TEXT
          data: |
            set -euo pipefail
            first={{Task.Param.ChunkStart}}
            end=$((first + {{Param.ChunkSize}} - 1))
            if ((end > {{Param.LastFrame}})); then end={{Param.LastFrame}}; fi
            exec "{{Param.Papilio}}" render --quiet --progress openjd --no-overwrite \
              --frames "$first-$end" \
              --output "{{Param.Output}}" {{Param.RenderArgs}}
