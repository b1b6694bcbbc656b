schema_version: 1
name: "a\nb\e[31m"
analysis: {type: static}
rotor: {blade: {elements: "a\nb"}}
