# papilio as an Open Job Description job in two steps: Cache plans and flies
# the clip's cast once into a flight cache; Render, which depends on it, has
# one task per chunk of frames, each reading the cache (docs/farm.md "A
# flight cache"), so no task plans or flies again.
#   openjd-cli run docs/farm/papilio_render_cached.openjd.yaml \
#     -p Output=/shared/shot/frame_####.png -p Cache=/shared/shot/flight.papilio-cache
specificationVersion: 'jobtemplate-2023-09'
name: papilio render from a flight cache
parameterDefinitions:
  - name: Papilio
    type: STRING
    description: The papilio binary on the workers.
    default: papilio
  - name: Output
    type: STRING
    description: A '#' frame pattern on a folder every worker sees.
  - name: Cache
    type: STRING
    description: The flight cache's file, on a folder every worker sees.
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
  - name: SceneArgs
    type: STRING
    description: The scene's options (--scene F, --set K=V), the same for both steps.
    default: ''
  - name: RenderArgs
    type: STRING
    description: Options of the render's look (--size WxH, --msaa N, --camera MODE).
    default: ''
steps:
  - name: Cache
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
            exec "{{Param.Papilio}}" simulate --quiet --cache "{{Param.Cache}}" {{Param.SceneArgs}}
  - name: Render
    dependencies:
      - dependsOn: Cache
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
              --cache "{{Param.Cache}}" --frames "$first-$end" \
              --output "{{Param.Output}}" {{Param.SceneArgs}} {{Param.RenderArgs}}
